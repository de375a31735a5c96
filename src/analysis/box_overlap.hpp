// box_overlap: how much of the smaller of two axis-aligned boxes lies inside the other. One
// definition for correspond (is a pair the same part edited in place?) and compare_parts (did a
// part go elsewhere?).
#pragma once

#include <algorithm>
#include <optional>

#include "io/mesh.hpp"

namespace meshlog {

// The shared volume over the smaller box's, 0..1, measured over the axes where both boxes are
// thicker than `flat` (so a plate that grew still overlaps itself); 0 when the boxes are apart
// by more than `flat` along any axis (a plate lifted off its old place), and nothing when no
// axis is thicker than `flat`.
inline std::optional<double> box_overlap(const Vec3& a_min, const Vec3& a_max, const Vec3& b_min,
                                         const Vec3& b_max, double flat) {
  const Vec3 span = a_max.cwiseMin(b_max) - a_min.cwiseMax(b_min);
  if ((span.array() < -flat).any()) return 0.0;
  const Vec3 shared = span.cwiseMax(0.0);
  const Vec3 smaller = (a_max - a_min).cwiseMin(b_max - b_min);
  double inter = 1, whole = 1;
  bool any = false;
  for (int k = 0; k < 3; ++k) {
    if (!(smaller[k] > flat)) continue;
    inter *= shared[k];
    whole *= smaller[k];
    any = true;
  }
  if (!any) return std::nullopt;
  return whole > 0 ? inter / whole : 0.0;
}

}  // namespace meshlog
