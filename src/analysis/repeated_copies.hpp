// repeated_copies: equally spaced rows among the centroids of one self-similarity group (§5.2,
// Fig. 5).
#pragma once

#include <cstdint>
#include <vector>

#include "io/mesh.hpp"

namespace meshlog {

// One row of repeated copies: members[i] sits at members[0] + i * step, each within the tolerance.
struct CopyRow {
  std::vector<uint32_t> members;  // indices into the input, in order along `step`; at least 3
  Vec3 step = Vec3::Zero();       // the spacing T, from members[i] to members[i + 1]
};

// centroids: #N points, the members of one self-similarity group in one frame. Non-finite points
//   are never members.
// tolerance: absolute length (the caller passes sigma * scale); a point is a member when its
//   distance from the row's line (the cross-product check of Fig. 5) and its distance from the
//   nearest whole multiple of the spacing (the modulo check) are both at most this. Negative or
//   NaN counts as 0.
// seeds: empty (every point may start a row), or #N flags: only rows through a flagged point are
//   sought. detect_operations flags the new copies, the only rows it reports.
// Returns disjoint rows, in the order found, each with >= 3 consecutive members: a point two
//   spacings past the end of a row is not a member (the rows are equally spaced, no holes). The
//   step's first non-negligible coordinate is positive, so the result does not depend on which
//   end a seed happened to be.
// Cost: about N distance computations and 64 row walks per seed.
std::vector<CopyRow> repeated_copies(const std::vector<Vec3>& centroids, double tolerance,
                                     const std::vector<char>& seeds = {});

}  // namespace meshlog
