// weld_positions: merge exactly-equal positions, the way a triangle soup (STL) becomes a mesh.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "io/mesh.hpp"

namespace meshlog {

struct Weld {
  // No two positions were equal: the input is its own weld, and remap and positions are left
  // empty (an indexed file that shares its vertices costs no copy).
  bool unchanged = false;
  std::vector<uint32_t> remap;  // #V: welded index of every input position
  std::vector<Vec3> positions;  // #W < #V unique positions, in order of first occurrence
};

// Welds positions whose coordinates have identical bit patterns (-0.0 counts as 0.0; no
// tolerance: near-equal points stay apart, so welding never changes the geometry).
//   positions: #V points, #V < 2^32. NaNs are welded with equal NaNs, never with numbers.
//   expected_unique: how many distinct positions to size the table for (a hint: it grows).
// Expected O(#V) time (open-addressing hash table).
Weld weld_positions(std::span<const Vec3> positions, size_t expected_unique = 0);

}  // namespace meshlog
