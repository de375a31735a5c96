// weld_positions: merge exactly-equal positions, the way a triangle soup (STL) becomes a mesh.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "io/mesh.hpp"

namespace meshlog {

struct Weld {
  std::vector<uint32_t> remap;  // #V: welded index of every input position
  std::vector<Vec3> positions;  // #W <= #V unique positions, in order of first occurrence
};

// Welds positions whose coordinates have identical bit patterns (-0.0 counts as 0.0; no
// tolerance: near-equal points stay apart, so welding never changes the geometry).
//   positions: #V points, #V < 2^32. NaNs are welded with equal NaNs, never with numbers.
// Expected O(#V) time (open-addressing hash table).
Weld weld_positions(std::span<const Vec3> positions);

}  // namespace meshlog
