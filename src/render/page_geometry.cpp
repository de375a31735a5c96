#include "render/page_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "render/cluster_vertices.hpp"

namespace meshlog {

static PageSurface quantize(const ClusteredSurface& s, uint64_t source_triangles) {
  PageSurface out;
  out.source_triangles = source_triangles;
  if (s.positions.empty()) return out;
  Vec3 lo = s.positions[0], hi = s.positions[0];
  for (const Vec3& p : s.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  out.min = lo;
  out.size = hi - lo;
  out.positions.reserve(s.positions.size() * 3);
  for (const Vec3& p : s.positions) {
    for (int a = 0; a < 3; ++a) {
      double f = out.size[a] > 0 ? (p[a] - lo[a]) / out.size[a] : 0;
      out.positions.push_back(uint16_t(std::lround(std::clamp(f, 0.0, 1.0) * 65535)));
    }
  }
  out.triangles.reserve(s.triangles.size() * 3);
  for (const auto& t : s.triangles) out.triangles.insert(out.triangles.end(), t.begin(), t.end());
  return out;
}

PageGeometry page_geometry(const Report& report, uint64_t triangle_budget) {
  PageGeometry g;
  // First the distinct surfaces, so that the budget is shared out over what is stored.
  struct Source {
    uint32_t keyframe, component;
  };
  std::vector<Source> sources;
  std::unordered_map<uint64_t, uint32_t> by_hash;
  g.parts.resize(report.keyframes.size());
  for (uint32_t k = 0; k < report.keyframes.size(); ++k) {
    const Keyframe& kf = report.keyframes[k];
    for (uint32_t c = 0; c < kf.components.size(); ++c) {
      uint64_t hash = kf.components[c].hash;
      // Hash 0: no surface kept, nothing to share.
      auto [it, fresh] = by_hash.try_emplace(hash, uint32_t(sources.size()));
      if (fresh || hash == 0) {
        it->second = uint32_t(sources.size());
        sources.push_back({k, c});
        g.source_triangles += kf.surface(c).triangles.size();
      }
      g.parts[k].push_back(hash == 0 ? uint32_t(sources.size() - 1) : it->second);
    }
  }
  g.decimated = g.source_triangles > triangle_budget;
  double share = g.decimated ? double(triangle_budget) / double(g.source_triangles) : 1;
  for (const Source& s : sources) {
    PartSurface surface = report.keyframes[s.keyframe].surface(s.component);
    // A few triangles at least, so that a small part stays a shape rather than vanishing.
    size_t budget =
        std::max<size_t>(12, size_t(std::floor(double(surface.triangles.size()) * share)));
    ClusteredSurface shown = decimate_to(surface.positions, surface.triangles, budget);
    g.triangles += shown.triangles.size();
    g.surfaces.push_back(quantize(shown, surface.triangles.size()));
  }
  return g;
}

}  // namespace meshlog
