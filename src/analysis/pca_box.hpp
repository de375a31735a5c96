// pca_box: the paper's area-weighted PCA-aligned bounding box of one part (§4.1).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>

#include "io/mesh.hpp"

namespace meshlog {

struct PcaBox {
  double area = 0;                                     // sum of the triangle areas
  Vec3 centroid = Vec3::Zero();                        // sum A_i v_i / sum A_i
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns: unit axes of w, h, d; det +1
  Vec3 extents = Vec3::Zero();                         // w >= h >= d: spread along each axis
  Vec3 box_center = Vec3::Zero();                      // centre of the box, global coordinates
  double volume = 0;                                   // w * h * d
};

// The PCA box of a welded triangle set (normally one connected component).
//   positions: #V points, each used by some triangle (unused points would still be weighted 0
//              and still widen the box).
//   triangles: #F index triples, each index < #V; degenerate triangles add zero area.
// Vertex i weighs A_i, the summed area of its incident triangles (paper: "weighted by the
// cumulative area of parent faces") in the centroid, so a finer triangulation of one half does
// not pull it there. The axes come from the exact second moment of the surface (independent of
// the triangulation; the vertex-weighted covariance tilts a coarse box); they are ordered by
// extent, not by eigenvalue, so w >= h >= d holds for the box itself.
// When two or three eigenvalues agree within 1e-9 relative (a square, a cube, a sphere), the
// eigenvectors in that subspace are arbitrary; the axes are then chosen among directions of the
// geometry (edges for a plane, face normals for space) as the smallest box, so the extents do not
// depend on how the part is rotated. O(#V + #F).
PcaBox pca_box(std::span<const Vec3> positions, std::span<const std::array<uint32_t, 3>> triangles);

}  // namespace meshlog
