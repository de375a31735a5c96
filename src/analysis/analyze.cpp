#include "analysis/analyze.hpp"

#include "analysis/build_flows.hpp"
#include "analysis/correspond.hpp"
#include "analysis/detect_operations.hpp"

namespace meshlog {

namespace {

// Frame j restores frame k when its geometry equals k's (Keyframe::geometry_hash) and not that of
// the frame right before it (that would be an unchanged step, not a revert); the latest such k.
std::vector<int32_t> find_restores(const std::vector<Keyframe>& frames) {
  std::vector<int32_t> restores(frames.size(), -1);
  for (size_t j = 2; j < frames.size(); ++j) {
    const uint64_t h = frames[j].geometry_hash;
    if (h == 0 || frames[j].components.empty() || h == frames[j - 1].geometry_hash) continue;
    for (size_t k = j - 1; k-- > 0;) {
      if (frames[k].geometry_hash == h) {
        restores[j] = static_cast<int32_t>(k);
        break;
      }
    }
  }
  return restores;
}

}  // namespace

Timeline analyze(const std::vector<Keyframe>& frames, const AnalysisOptions& options) {
  const Correspondence correspondence = correspond(frames, options);
  Timeline timeline = build_flows(frames, correspondence);
  detect_operations(frames, timeline, options, correspondence.model);
  timeline.restores = find_restores(frames);
  return timeline;
}

}  // namespace meshlog
