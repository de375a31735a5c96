#include "render/render_png.hpp"

#include <fmt/format.h>

#include <map>

#include "render/style.hpp"
#include "render/write_png.hpp"

namespace meshlog {

OrthoView step_view(const Report& report, const StepImageOptions& options) {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const Keyframe& k : report.keyframes) {
    if (k.components.empty()) continue;
    lo = lo.cwiseMin(k.bbox_min);
    hi = hi.cwiseMax(k.bbox_max);
  }
  if (!(lo.x() <= hi.x())) lo = hi = Vec3::Zero();
  return frame_box(lo, hi, options.z_up, 0, 0, options.panel_width, options.height, options.margin);
}

// The op a part is drawn in: the most telling of its step's events (a birth or death over a
// resize over a move, as the timeline ranks them).
static int rank(Op op) {
  switch (op) {
    case Op::added:
    case Op::deleted:
      return 5;
    case Op::duplicated:
    case Op::instanced:
    case Op::repeated_copy:
      return 4;
    case Op::size_increased:
    case Op::size_decreased:
    case Op::reshaped:
      return 3;
    case Op::polycount_increased:
    case Op::polycount_decreased:
      return 2;
    case Op::rotated:
    case Op::translated:
      return 1;
    case Op::model_transformed:
      return 0;
  }
  return 0;
}

Image render_step_image(const Report& report, uint32_t k, const StepImageOptions& options) {
  const FrameInfo& frame = report.frames[report.analysed[k]];
  uint32_t from = 0;
  for (uint32_t j = 0; j < report.analysed.size(); ++j)
    if (int32_t(report.analysed[j]) == frame.step_from) from = j;
  std::map<uint32_t, Op> op_of;  // flow id -> the op it is drawn in
  for (const Event& e : report.timeline.events) {
    if (e.frame != k || e.op == Op::model_transformed) continue;
    auto [it, fresh] = op_of.emplace(e.flow, e.op);
    if (!fresh && rank(e.op) > rank(it->second)) it->second = e.op;
  }
  Image image(2 * options.panel_width, options.height, kPictureBackground);
  OrthoView view = step_view(report, options);
  for (int side = 0; side < 2; ++side) {
    uint32_t kf = side == 0 ? from : k;
    OrthoView v = view;
    v.x0 += side * options.panel_width;
    const Keyframe& keyframe = report.keyframes[kf];
    for (uint32_t c = 0; c < keyframe.components.size(); ++c) {
      uint32_t flow = report.timeline.flow_of[kf][c];
      auto it = op_of.find(flow);
      // The old side shows what goes (deleted) and what changes; an addition is only on the
      // new side.
      uint32_t colour = kUnchangedPart;
      if (it != op_of.end() && !(side == 0 && it->second == Op::added)) colour = op_rgb(it->second);
      PartSurface s = keyframe.surface(c);
      draw_triangles(image, v, s.positions, s.triangles, colour, side * options.panel_width,
                     (side + 1) * options.panel_width);
    }
  }
  // A thin line between the panels.
  for (int y = 0; y < image.height; ++y)
    for (int c = 0; c < 3; ++c)
      image.rgb[(size_t(y) * image.width + options.panel_width) * 3 + c] = 0xd0;
  return image;
}

std::vector<StepPicture> render_step_pictures(const Report& report,
                                              const StepImageOptions& options) {
  std::vector<StepPicture> out;
  size_t shown = 0;
  for (uint32_t k = 0; k < report.keyframes.size(); ++k) {
    const FrameInfo& f = report.frames[report.analysed[k]];
    if (f.context) continue;
    ++shown;
    if (f.step_from < 0) continue;
    StepPicture p;
    p.name = f.commit.empty() ? fmt::format("{:03}.png", shown)
                              : fmt::format("{:03}-{}.png", shown, f.commit.substr(0, 7));
    p.png = encode_png(render_step_image(report, k, options));
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace meshlog
