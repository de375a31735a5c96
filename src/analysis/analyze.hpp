// analyze: the whole engine, keyframes -> timeline (correspond, build_flows, detect_operations).
#pragma once

#include <vector>

#include "analysis/keyframe.hpp"
#include "analysis/options.hpp"
#include "analysis/timeline.hpp"

namespace meshlog {

Timeline analyze(const std::vector<Keyframe>& frames, const AnalysisOptions& options = {});

}  // namespace meshlog
