// part_hierarchy: the paper's one-level forest of parts (§4.1 "Part-based hierarchy").
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "analysis/keyframe.hpp"

namespace meshlog {

// True when all 8 corners of `inner`'s PCA box lie in `outer`'s PCA box grown by `tolerance`
// on every side (so flat boxes, d = 0, can contain and be contained).
bool box_contains(const Component& outer, const Component& inner, double tolerance);

// The parent of every component: among the components whose box contains its box
// (box_contains), the one with the largest volume; ties go to the larger area, then the lower
// index. Only a component that ranks strictly higher (larger volume, or equal volume and larger
// area) can be a parent, so two identical coincident boxes are both roots.
//   components: #C parts; reads axes, extents, box_center, volume, area.
//   tolerance: absolute length, >= 0 (the caller uses epsilon * scale).
// Returns #C parent indices, -1 for a root. A multi-level hash grid over the axis-aligned bounds
// of the boxes finds the candidates: each box is stored in at most 8 cells of the level whose
// cells are as large as the box, so the cost is about #C * (levels + containing boxes).
std::vector<int32_t> part_hierarchy(std::span<const Component> components, double tolerance);

}  // namespace meshlog
