// self_similarity_groups: parts of one frame that are copies of each other (§4.1, eq. 2).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "analysis/keyframe.hpp"

namespace meshlog {

struct Groups {
  std::vector<uint32_t> group;  // #C: group of every component
  uint32_t count = 0;           // groups, numbered 0..count-1 in order of their first component
};

// True when two parts have the same shape for grouping purposes. With
//   tol = max(absolute_tolerance, 1e-4 * max(|e|, |e'|))   (e = extents; float noise of real
//   files is ~1e-6 relative) and r = tol / max(|e|, |e'|),
// they are similar when E_S = ||e - e'|| <= tol (eq. 2) and |A - A'| <= 2 r max(A, A').
// The area test is beyond the paper: boxes alone cannot tell a cube from the sphere inside it.
// Its 2r is what a uniform scaling by 1 + r changes the area by, so it never rejects a pair the
// box test accepts for a mere scale within tolerance.
bool self_similar(const Component& a, const Component& b, double absolute_tolerance);

// Groups = the transitive closure of self_similar, by union-find over candidate pairs from a hash
// grid over (extents, log area) with one grid per octave of |extents| (cells as large as the
// tolerance of that octave), so the cost is about linear in #C, not quadratic.
//   components: #C parts; reads extents and area.
//   absolute_tolerance: >= 0, normally epsilon * scale.
Groups self_similarity_groups(std::span<const Component> components, double absolute_tolerance);

}  // namespace meshlog
