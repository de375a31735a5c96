// Based on: 3D Timeline (Doboš, Mitra, Steed 2014), §4 "Segmentation". The paper clusters faces
// hierarchically until "disjoint manifold components" remain; those are the connected components
// over shared vertices, which union-find finds directly in near-linear time.
#include "analysis/connected_components.hpp"

#include <Eigen/Geometry>
#include <numeric>

namespace meshlog {

bool is_degenerate(std::span<const Vec3> positions, const std::array<uint32_t, 3>& t) {
  const size_t n = positions.size();
  if (t[0] >= n || t[1] >= n || t[2] >= n) return true;
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const Vec3 cross = (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]);
  return !(cross.squaredNorm() > 0);  // also rejects NaN
}

namespace {

uint32_t find(std::vector<uint32_t>& parent, uint32_t v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

}  // namespace

Components connected_components(std::span<const Vec3> positions,
                                std::span<const std::array<uint32_t, 3>> triangles) {
  std::vector<uint32_t> parent(positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<uint32_t> size(positions.size(), 1);
  std::vector<char> valid(triangles.size());
  const auto unite = [&](uint32_t a, uint32_t b) {
    a = find(parent, a);
    b = find(parent, b);
    if (a == b) return;
    if (size[a] < size[b]) std::swap(a, b);
    parent[b] = a;
    size[a] += size[b];
  };
  for (size_t f = 0; f < triangles.size(); ++f) {
    valid[f] = !is_degenerate(positions, triangles[f]);
    if (!valid[f]) continue;
    unite(triangles[f][0], triangles[f][1]);
    unite(triangles[f][0], triangles[f][2]);
  }

  // Number the roots as they are first met in triangle order, so the numbering is deterministic.
  Components out;
  out.triangle_component.assign(triangles.size(), -1);
  std::vector<int32_t> number(positions.size(), -1);
  for (size_t f = 0; f < triangles.size(); ++f) {
    if (!valid[f]) continue;
    const uint32_t root = find(parent, triangles[f][0]);
    if (number[root] < 0) number[root] = static_cast<int32_t>(out.count++);
    out.triangle_component[f] = number[root];
  }
  return out;
}

}  // namespace meshlog
