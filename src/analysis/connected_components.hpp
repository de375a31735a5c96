// connected_components: split welded triangles into parts that share vertices.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "io/mesh.hpp"

namespace meshlog {

struct Components {
  std::vector<int32_t> triangle_component;  // #F: component of each triangle, -1 if degenerate
  uint32_t count = 0;                       // components, numbered 0..count-1
};

// True when triangle t of `positions` has no area: two equal indices, an index out of range, or
// a cross product of exactly zero (collinear or coincident corners).
bool is_degenerate(std::span<const Vec3> positions, const std::array<uint32_t, 3>& t);

// Connected components over shared vertices, by union-find (util/union_find.hpp).
//   positions: #V welded points (equal points must share one index, see weld_positions).
//   triangles: #F index triples; degenerate ones (is_degenerate) belong to no component and do
//              not connect anything.
// Components are numbered in the order of their first triangle in `triangles`. Near-linear in
// #V + #F.
Components connected_components(std::span<const Vec3> positions,
                                std::span<const std::array<uint32_t, 3>> triangles);

}  // namespace meshlog
