// descriptor_errors: the paper's errors between two part descriptors — E_S (eq. 2), E_L (eq. 3
// and our aligned variant) and the affinity S (eq. 4) — in one place, for correspondence,
// self-similarity grouping and frame alignment, together with the k-d tree point and search
// radius that must stay in step with S (a partner the score accepts must lie within the radius).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>

#include "analysis/keyframe.hpp"

namespace meshlog {

// E_S (eq. 2): the distance between the PCA extents (w, h, d) of two parts.
inline double shape_error(const Component& a, const Component& b) {
  return (a.extents - b.extents).norm();
}

// E_L. offset = v̄ - v̄_P, the centroid's offset from its parent's (from the origin for a root).
// Rotation-blind (eq. 3): the difference of the offsets' lengths. Aligned (ours, when both frames
// share one coordinate system): the mean of the vector offset error and the absolute centroid
// error, so a twin on the other side of the model is far (see correspond).
inline double location_error(const Vec3& offset_a, const Vec3& offset_b) {
  return std::abs(offset_a.norm() - offset_b.norm());
}
inline double location_error_aligned(const Vec3& offset_a, const Vec3& offset_b,
                                     const Vec3& centroid_a, const Vec3& centroid_b) {
  return 0.5 * ((offset_a - offset_b).norm() + (centroid_a - centroid_b).norm());
}

// S (eq. 4) over the model size: alpha E_S + (1 - alpha) E_L, divided by `scale` (> 0).
inline double affinity(double shape, double location, double alpha, double scale) {
  return (alpha * shape + (1 - alpha) * location) / scale;
}

// The point a part is indexed at for candidate search: [alpha e, (1 - alpha) v̄] / scale in
// aligned mode (6 values), [alpha e, (1 - alpha) ||offset||, 0, 0] / scale otherwise (4 used).
// Euclidean distance between two points is then at most S (blind) or 2 S (aligned: the absolute
// error is at most twice E_L).
struct MatchPoint {
  std::array<double, 6> values{};
  uint32_t size = 0;
  operator std::span<const double>() const { return {values.data(), size}; }
};
inline MatchPoint match_point(const Component& part, const Vec3& offset, bool aligned,
                              double alpha, double scale) {
  const double w = alpha / scale;
  const double l = (1 - alpha) / scale;
  if (aligned) {
    return {{w * part.extents.x(), w * part.extents.y(), w * part.extents.z(),
             l * part.centroid.x(), l * part.centroid.y(), l * part.centroid.z()},
            6};
  }
  return {{w * part.extents.x(), w * part.extents.y(), w * part.extents.z(), l * offset.norm(),
           0, 0},
          4};
}

// The largest S at which two parts may still be the same part: a move of up to `move` of the
// model size, and a change of the box diagonal of up to `resize` of the larger one.
inline double acceptance(const Component& a, const Component& b, double alpha, double scale,
                         double move, double resize) {
  const double size = std::max(a.extents.norm(), b.extents.norm()) / scale;
  return (1 - alpha) * move + alpha * resize * size;
}

// A radius around part c's match_point that holds the point of every partner acceptance() lets
// through (resize < 1). With a = |e_c| / scale: E_S >= |e_p| - |e_c| bounds the partner's size,
// which bounds the acceptance by L + R/(1-R) (L + alpha a), L = (1 - alpha) move, R = resize; the
// point distance is at most twice S. test_descriptor_errors checks this against random pairs.
inline double search_radius(const Component& c, double alpha, double scale, double move,
                            double resize) {
  const double l = (1 - alpha) * move;
  return 2 * (l + resize / (1 - resize) * (l + alpha * c.extents.norm() / scale));
}

}  // namespace meshlog
