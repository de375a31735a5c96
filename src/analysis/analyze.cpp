#include "analysis/analyze.hpp"

#include "analysis/build_flows.hpp"
#include "analysis/correspond.hpp"
#include "analysis/detect_operations.hpp"

namespace meshlog {

Timeline analyze(const std::vector<Keyframe>& frames, const AnalysisOptions& options) {
  Timeline timeline = build_flows(frames, correspond(frames, options));
  detect_operations(frames, timeline, options);
  return timeline;
}

}  // namespace meshlog
