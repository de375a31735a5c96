// correspond: the correspondence flow of §4.1 over a sequence of keyframes.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "analysis/keyframe.hpp"
#include "analysis/options.hpp"
#include "analysis/timeline.hpp"

namespace meshlog {

struct Link {
  int32_t frame = -1;      // -1: no predecessor (the part starts here)
  int32_t component = -1;
  bool ok() const { return frame >= 0; }
};

struct Correspondence {
  // pred[j][c]: the component in an earlier frame that component c of frame j continues: frame
  // j-1, or an earlier one when the part was hidden and came back (frame skipping). Each
  // component is the predecessor of at most one component.
  std::vector<std::vector<Link>> pred;
  // model[j]: the whole model's transform from frame j-1 to frame j when matching found one
  // (fit_model_transform), so detect_operations need not fit it again; nullopt otherwise.
  std::vector<std::optional<Similarity>> model;
};

// frames: the readable keyframes, oldest first.
Correspondence correspond(const std::vector<Keyframe>& frames, const AnalysisOptions& options = {});

}  // namespace meshlog
