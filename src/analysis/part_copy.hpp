// part_copy: whether one part's surface is another's turned by a quarter-turn rotation and moved,
// and a comparison of one pair of parts carried over to a pair of such copies. detect_operations
// uses them for twins edited alike (the 24 bottles of a wine rack, redrawn the same way): one
// registration serves every pair that is the same pair turned and moved, instead of one each.
#pragma once

#include <array>
#include <optional>
#include <utility>
#include <vector>

#include "analysis/compare_parts.hpp"
#include "analysis/keyframe.hpp"
#include "util/kd_tree.hpp"
#include "util/triangle_tree.hpp"

namespace meshlog {

// The 24 rotations that map the model's axes onto themselves (signed permutation matrices of
// determinant 1), the identity first. They map an axis-aligned box onto an axis-aligned box, so
// a comparison's boxes carry over exactly.
const std::array<Eigen::Matrix3d, 24>& quarter_turns();

// One surface's vertices sorted along one direction, for asking whether other surfaces are its
// copies: a vertex within eps of a point projects within eps of the point's projection, so the
// candidates of a lookup are a short run of the sorted list (a k-d tree's search cost the wine
// rack's copy search 18M of its 41M instructions, 12,640 lookups). A lookup whose run is long
// (vertices made to share a projection: a flat part across that direction) asks a k-d tree
// instead, so no input makes the lookups quadratic.
class CopyTest {
 public:
  explicit CopyTest(const PartSurface& original);

  // Whether `copy` is the original turned by `rotation` and moved by `shift` (x -> rotation * x
  // + shift): as many vertices and triangles, every vertex of the copy within `eps` of exactly
  // one mapped vertex of the original, no two on the same one (the vertices may come in any
  // order), and through that matching the same triangles (in any order, each from any corner,
  // the same way round), or the same surface cut into other triangles: every triangle one side
  // has and the other has not lies on the triangles only the other side has, within `eps` at
  // its centre and at the middle of each edge (an exporter splits the same quads along other
  // diagonals in twins it wrote apart). Then the copy lies within `eps` of the mapped original,
  // and the other way round.
  bool is_copy(const PartSurface& copy, const Eigen::Matrix3d& rotation, const Vec3& shift,
               double eps) const;

  // The unit direction of the projections (for tests that make vertices share one).
  static Vec3 direction();

 private:
  // The original's vertices within `eps` of p (inclusive), at most two: the count, and the
  // first one's index.
  size_t near(const Vec3& p, double eps, uint32_t& first) const;

  PartSurface original_;
  std::vector<std::pair<double, uint32_t>> along_;  // (projection, vertex), sorted
  std::vector<std::array<uint32_t, 3>> triangles_;  // canonical (below), sorted
  mutable std::optional<KdTree> tree_;  // of the vertices, made for the first long run (so a
                                        // CopyTest is one thread's)
};

// The comparison of (old, new) turned into that of (rotation * old + shift, rotation * new +
// shift), for a quarter turn: the motion conjugated by the map (the same turn about the mapped
// axis and centre, the move turned along), the same verdict and distance, the boxes and the
// regions mapped along.
PartComparison moved_comparison(PartComparison comparison, const Eigen::Matrix3d& rotation,
                                const Vec3& shift);

}  // namespace meshlog
