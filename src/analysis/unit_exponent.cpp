#include "analysis/unit_exponent.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace meshlog {

namespace {

constexpr int kBand = 64;                // sizes within 2^±kBand are analysed in the file's units
constexpr int kLargestCoordinate = 480;  // squares of coordinates stay far from overflow

Vec3 scaled(const Vec3& v, int shift) {
  return {std::ldexp(v.x(), shift), std::ldexp(v.y(), shift), std::ldexp(v.z(), shift)};
}

}  // namespace

int unit_exponent(std::span<const Vec3> positions) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};
  for (const Vec3& p : positions)
    for (int d = 0; d < 3; ++d)
      if (std::isfinite(p[d])) {
        lo[d] = std::min(lo[d], p[d]);
        hi[d] = std::max(hi[d], p[d]);
      }
  // Halves, so that a model spanning -1e308..1e308 does not overflow its own side length.
  double half_side = 0, largest = 0;
  for (int d = 0; d < 3; ++d) {
    if (!(lo[d] <= hi[d])) continue;
    half_side = std::max(half_side, hi[d] / 2 - lo[d] / 2);
    largest = std::max({largest, std::abs(lo[d]), std::abs(hi[d])});
  }
  if (!(half_side > 0)) return 0;
  const int side = std::ilogb(half_side) + 1;  // 2^(side-1) <= side length < 2^side
  const int reach = std::ilogb(largest);
  if (std::abs(side) <= kBand && reach <= kLargestCoordinate) return 0;
  return std::max(side, reach - kLargestCoordinate);
}

void express_in_unit(Keyframe& frame, int exponent) {
  const int shift = frame.unit_exponent - exponent;
  frame.unit_exponent = exponent;
  if (shift == 0) return;
  for (std::shared_ptr<const SurfaceData>& surface : frame.surfaces) {
    // A new surface (other bytes, not hashed yet): shared ones stay as they are.
    std::vector<Vec3> positions(surface->positions().begin(), surface->positions().end());
    for (Vec3& p : positions) p = scaled(p, shift);
    auto rescaled = std::make_shared<const SurfaceData>(
        std::move(positions), std::vector<SurfaceData::Triangle>(surface->triangles().begin(),
                                                                 surface->triangles().end()));
    surface = std::move(rescaled);
  }
  for (Component& c : frame.components) {
    c.area = std::ldexp(c.area, 2 * shift);
    c.centroid = scaled(c.centroid, shift);
    c.extents = scaled(c.extents, shift);
    c.box_center = scaled(c.box_center, shift);
    c.volume = std::ldexp(c.volume, 3 * shift);
    c.bounds_min = scaled(c.bounds_min, shift);
    c.bounds_max = scaled(c.bounds_max, shift);
  }
  frame.bbox_min = scaled(frame.bbox_min, shift);
  frame.bbox_max = scaled(frame.bbox_max, shift);
  frame.scale = std::ldexp(frame.scale, shift);
}

void express_in_common_unit(std::vector<Keyframe>& frames) {
  int common = std::numeric_limits<int>::min();
  for (const Keyframe& k : frames)
    if (!k.components.empty()) common = std::max(common, k.unit_exponent);
  if (common == std::numeric_limits<int>::min()) return;
  for (Keyframe& k : frames) express_in_unit(k, common);
}

}  // namespace meshlog
