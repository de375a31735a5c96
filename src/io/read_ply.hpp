// read_ply: Stanford PLY (ascii, binary_little_endian, binary_big_endian) -> Mesh.
#pragma once

#include <string_view>

#include "io/load_mesh.hpp"

namespace meshlog {

// Reads a PLY file held in memory.
//   bytes: the whole file. Element `vertex` must have scalar properties x, y, z of any PLY numeric
//          type (char/int8 ... double/float64, plus int64/uint64); element `face` needs a list
//          property `vertex_indices` or `vertex_index` (any count and index type). Every other
//          element and property, lists included, is skipped.
// Returns #V = the vertex count; faces with n indices become n-2 triangles (0, i, i+1). No names.
// Every count in the header is checked against the bytes that remain before anything is reserved,
// so a header claiming 10^12 vertices fails at once. The result may hold zero triangles; load_mesh
// rejects that. Errors name the line (header, ascii body) or byte offset (binary body).
LoadResult read_ply(std::string_view bytes);

}  // namespace meshlog
