#include "history/report.hpp"

#include <algorithm>
#include <cmath>

namespace meshlog {

Scale Report::scale() const {
  Scale s;
  for (const Keyframe& k : keyframes)
    if (k.scale > s.size) s = Scale(k.scale, k.unit_exponent);
  return s;
}

bool Report::z_up() const {
  // A model stands on the plane its author built it on: when exactly one of y = 0 and z = 0 is
  // (nearly) the bottom of its box, that axis is up; when both are, the flatter side is the
  // height (a floor plan, not a wall). Otherwise the format's habit decides.
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const Keyframe& k : keyframes) {
    if (k.components.empty()) continue;
    lo = lo.cwiseMin(k.bbox_min);
    hi = hi.cwiseMax(k.bbox_max);
  }
  double size = (hi - lo).norm();
  if (size > 0) {
    bool on_y = std::abs(lo.y()) < 0.02 * size, on_z = std::abs(lo.z()) < 0.02 * size;
    if (on_y != on_z) return on_z;
    if (on_y && on_z) return hi.z() - lo.z() < hi.y() - lo.y();
  }
  for (uint32_t f : analysed)
    if (frames[f].format == "stl") return true;
  return false;
}

}  // namespace meshlog
