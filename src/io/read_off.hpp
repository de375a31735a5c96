// read_off: Object File Format (OFF, COFF, NOFF, CNOFF, STOFF ...) text -> Mesh.
#pragma once

#include <string_view>

#include "io/load_mesh.hpp"

namespace meshlog {

// Reads an ASCII OFF file held in memory.
//   bytes: the whole file: a header word ending in "OFF" (the prefixes C, N, ST, 4 only announce
//          extra per-vertex data, which is skipped; 4OFF and BINARY are refused), the counts
//          "#V #F #E" (on the header line or the next), #V lines starting "x y z", then #F lines
//          "n i0 ... i(n-1)" (colours after the indices are skipped). `#` starts a comment.
// Returns #V positions; each n-gon becomes n-2 triangles (i0, ik, ik+1). No names. The counts
// are checked against the bytes left before anything is reserved. The result may hold zero
// triangles; load_mesh rejects that. Errors name the line.
LoadResult read_off(std::string_view bytes);

}  // namespace meshlog
