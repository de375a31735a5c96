// render_png: one picture per step for places without a GPU or a browser (a CI job's comment on
// a pull request) — the version before and the version after side by side, the parts the step
// changed in the colours of their operations, the rest grey, under one fixed camera that frames
// the model over the whole history.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "history/report.hpp"
#include "render/rasterize.hpp"

namespace meshlog {

struct StepImageOptions {
  int panel_width = 480;  // each of the two panels
  int height = 360;
  int margin = 16;    // pixels kept free around the model in each panel
  bool z_up = false;  // stand the model on z rather than y (Report::z_up)
};

inline constexpr uint32_t kPictureBackground = 0xffffff;
inline constexpr uint32_t kUnchangedPart = 0xb4b9c1;

// The camera of every picture of the report: frame_box of all keyframes' boxes together, in the
// left panel (the right panel is the same shifted by panel_width).
OrthoView step_view(const Report& report, const StepImageOptions& options);

// Keyframe k's step (precondition: k < report.keyframes.size() and its frame has a step_from):
// on the left the version the step is from, on the right version k.
Image render_step_image(const Report& report, uint32_t k, const StepImageOptions& options);

struct StepPicture {
  std::string name;  // "003-1a2b3c4.png" (the shown step's number and commit), "003.png" without
  std::string png;
};

// The pictures of every shown step (not -n's context, not a first version), oldest first.
std::vector<StepPicture> render_step_pictures(const Report& report,
                                              const StepImageOptions& options);

}  // namespace meshlog
