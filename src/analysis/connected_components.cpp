// Based on: 3D Timeline (Doboš, Mitra, Steed 2014), §4 "Segmentation". The paper clusters faces
// hierarchically until "disjoint manifold components" remain; those are the connected components
// over shared vertices, which union-find finds directly in near-linear time.
#include "analysis/connected_components.hpp"

#include <Eigen/Geometry>

#include "util/union_find.hpp"

namespace meshlog {

bool is_degenerate(std::span<const Vec3> positions, const std::array<uint32_t, 3>& t) {
  const size_t n = positions.size();
  if (t[0] >= n || t[1] >= n || t[2] >= n) return true;
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const Vec3 cross = (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]);
  return !(cross.squaredNorm() > 0);  // also rejects NaN
}

Components connected_components(std::span<const Vec3> positions,
                                std::span<const std::array<uint32_t, 3>> triangles) {
  UnionFind sets(positions.size());
  Components out;
  // -1 for a degenerate triangle, numbered below; every entry is written here, none zero-filled.
  out.triangle_component.reserve(triangles.size());
  for (const std::array<uint32_t, 3>& t : triangles) {
    const bool valid = !is_degenerate(positions, t);
    out.triangle_component.push_back(valid ? 0 : -1);
    if (!valid) continue;
    sets.join(t[0], t[1]);
    sets.join(t[0], t[2]);
  }

  // Number the roots as they are first met in triangle order, so the numbering is deterministic
  // (and does not depend on which vertex is a set's root).
  std::vector<int32_t> number(positions.size(), -1);
  for (size_t f = 0; f < triangles.size(); ++f) {
    if (out.triangle_component[f] < 0) continue;
    const uint32_t root = sets.find(triangles[f][0]);
    if (number[root] < 0) number[root] = static_cast<int32_t>(out.count++);
    out.triangle_component[f] = number[root];
  }
  return out;
}

}  // namespace meshlog
