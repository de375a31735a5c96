// detect_operations: the editing operations of §5.1 on the rows of Φ.
#pragma once

#include <optional>
#include <vector>

#include "analysis/keyframe.hpp"
#include "analysis/options.hpp"
#include "analysis/timeline.hpp"

namespace meshlog {

// Fills timeline.events (sorted by frame, flow, op) and sets Flow::group of duplicates to their
// template's id. `timeline` comes from build_flows over the same frames.
// models: empty, or per frame the whole model's transform from the frame before (as correspond
// found it); empty means detect_operations fits them itself.
void detect_operations(const std::vector<Keyframe>& frames, Timeline& timeline,
                       const AnalysisOptions& options = {},
                       const std::vector<std::optional<Similarity>>& models = {});

}  // namespace meshlog
