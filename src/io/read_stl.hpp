// read_stl: STL bytes (binary or ASCII) -> a triangle soup Mesh.
#pragma once

#include <string_view>

#include "io/load_mesh.hpp"

namespace meshlog {

// Reads an STL file held in memory.
//   bytes: the whole file. It is binary when its size is exactly 84 + 50 * (the uint32 facet
//          count at byte 80), whatever its first bytes say (many binary files begin with
//          "solid"); otherwise ASCII when it reads as text starting with `solid` (`solid name`
//          ... `endsolid`, possibly several solids); otherwise binary again when it is longer
//          than the count needs (padding, a trailing newline: the rest is ignored with a
//          warning) or the count is 0 and whole facets follow (counted from the length, with a
//          warning). Shorter than the count needs is an error that says "shorter".
// Returns a soup: 3 new positions per facet, #V = 3 * #F, no welding (the analysis welds).
// Each ASCII solid names its facets (triangle_names; names deduplicated); binary STL has no
// names. The result may hold zero triangles; load_mesh rejects that. Errors name the byte offset
// (binary) or line (ASCII), e.g. "stl: line 7: expected 'vertex', found 'vertx'".
LoadResult read_stl(std::string_view bytes);

}  // namespace meshlog
