#include "render/cluster_vertices.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace meshlog {

ClusteredSurface cluster_vertices(std::span<const Vec3> positions,
                                  std::span<const std::array<uint32_t, 3>> triangles,
                                  uint32_t cells) {
  ClusteredSurface out;
  if (positions.empty()) return out;
  Vec3 lo = positions[0], hi = positions[0];
  for (const Vec3& p : positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  double side = (hi - lo).maxCoeff() / std::max<uint32_t>(cells, 1);
  if (!(side > 0)) side = 1;
  std::unordered_map<uint64_t, uint32_t> cell_index;
  std::vector<uint32_t> cluster_of(positions.size());
  std::vector<Vec3> sum;
  std::vector<uint32_t> count;
  for (size_t i = 0; i < positions.size(); ++i) {
    uint64_t key = 0;
    for (int a = 0; a < 3; ++a) {
      auto c = uint64_t(std::clamp((positions[i][a] - lo[a]) / side, 0.0, 1048575.0));
      key = key << 21 | c;
    }
    auto [it, fresh] = cell_index.emplace(key, uint32_t(sum.size()));
    if (fresh) {
      sum.push_back(Vec3::Zero());
      count.push_back(0);
    }
    sum[it->second] += positions[i];
    ++count[it->second];
    cluster_of[i] = it->second;
  }
  out.positions.resize(sum.size());
  for (size_t c = 0; c < sum.size(); ++c) out.positions[c] = sum[c] / count[c];
  for (const auto& t : triangles) {
    std::array<uint32_t, 3> m{cluster_of[t[0]], cluster_of[t[1]], cluster_of[t[2]]};
    if (m[0] == m[1] || m[1] == m[2] || m[0] == m[2]) continue;
    // From its smallest corner on, so that a triangle and its rotations compare equal.
    std::rotate(m.begin(), std::min_element(m.begin(), m.end()), m.end());
    out.triangles.push_back(m);
  }
  std::sort(out.triangles.begin(), out.triangles.end());
  out.triangles.erase(std::unique(out.triangles.begin(), out.triangles.end()), out.triangles.end());
  return out;
}

ClusteredSurface decimate_to(std::span<const Vec3> positions,
                             std::span<const std::array<uint32_t, 3>> triangles, size_t budget) {
  if (triangles.size() <= budget)
    return {{positions.begin(), positions.end()}, {triangles.begin(), triangles.end()}};
  ClusteredSurface best;
  for (double cells = 1024; cells >= 1; cells /= 1.5) {
    best = cluster_vertices(positions, triangles, uint32_t(cells));
    if (best.triangles.size() <= budget) break;
  }
  return best;
}

}  // namespace meshlog
