// part_copy: whether one part's surface is another's turned by a quarter-turn rotation and moved,
// and a comparison of one pair of parts carried over to a pair of such copies. detect_operations
// uses them for twins edited alike (the 24 bottles of a wine rack, redrawn the same way): one
// registration serves every pair that is the same pair turned and moved, instead of one each.
#pragma once

#include <array>
#include <optional>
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

// One surface's vertices in a tree, for asking whether other surfaces are its copies.
class CopyTest {
 public:
  explicit CopyTest(const PartSurface& original);

  // Whether `copy` is the original turned by `rotation` and moved by `shift` (x -> rotation * x
  // + shift): as many vertices and triangles, every vertex of the copy within `eps` of exactly
  // one mapped vertex of the original, no two on the same one (the vertices may come in any
  // order), and through that matching the same triangles (in any order, each from any corner,
  // the same way round), or the same surface cut into other triangles: every triangle one side
  // has and the other has not lies on the other side's surface, within `eps` at its centre and
  // at the middle of each edge (an exporter splits the same quads along other diagonals in
  // twins it wrote apart). Then the copy lies within `eps` of the mapped original, and the other
  // way round.
  bool is_copy(const PartSurface& copy, const Eigen::Matrix3d& rotation, const Vec3& shift,
               double eps) const;

 private:
  PartSurface original_;
  KdTree vertices_;
  std::vector<std::array<uint32_t, 3>> triangles_;  // canonical (below), sorted
  mutable std::optional<TriangleTree> surface_;     // of the original, made when first needed
};

// The comparison of (old, new) turned into that of (rotation * old + shift, rotation * new +
// shift), for a quarter turn: the motion conjugated by the map (the same turn about the mapped
// axis and centre, the move turned along), the same verdict and distance, the boxes and the
// regions mapped along.
PartComparison moved_comparison(PartComparison comparison, const Eigen::Matrix3d& rotation,
                                const Vec3& shift);

}  // namespace meshlog
