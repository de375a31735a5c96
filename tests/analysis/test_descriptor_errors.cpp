// The candidate search of correspond must find every partner the score accepts: for any two
// parts with S <= acceptance, the distance of their match points is within the search radius
// of either. Checked on random descriptors over the whole range of sizes and moves that the
// acceptance lets through, with correspond's own allowances.
#include <catch2/catch.hpp>

#include <random>

#include "analysis/descriptor_errors.hpp"
#include "draw_vec3.hpp"

using namespace meshlog;

namespace {

// correspond.cpp's allowances (kMoveAllowance, kResizeAllowance).
constexpr double kMove = 0.25;
constexpr double kResize = 0.6;

double point_distance(const MatchPoint& a, const MatchPoint& b) {
  double sum = 0;
  for (uint32_t k = 0; k < a.size; ++k) sum += (a.values[k] - b.values[k]) * (a.values[k] - b.values[k]);
  return std::sqrt(sum);
}

}  // namespace

TEST_CASE("search_radius: holds every partner that the affinity accepts", "[analysis]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0, 1);
  auto draw = [&] { return unit(rng); };
  auto centred = [&] { return unit(rng) - 0.5; };
  const double scale = 10;
  int accepted = 0;
  for (bool aligned : {false, true}) {
    for (double alpha : {0.0, 0.3, 0.7, 1.0}) {
      for (int i = 0; i < 20000; ++i) {
        Component a, b;
        const double size_a = scale * std::pow(10.0, -3 * unit(rng));
        const double size_b = size_a * (0.3 + 2 * unit(rng));
        a.extents = size_a * draw_vec3(draw);
        b.extents = size_b * draw_vec3(draw);
        a.centroid = scale * draw_vec3(draw);
        b.centroid = a.centroid + 0.4 * scale * draw_vec3(centred);
        const Vec3 offset_a = a.centroid - scale * Vec3(0.5, 0.5, 0.5) * unit(rng);
        const Vec3 offset_b = b.centroid - scale * Vec3(0.5, 0.5, 0.5) * unit(rng);
        const double location = aligned
                                    ? location_error_aligned(offset_a, offset_b, a.centroid, b.centroid)
                                    : location_error(offset_a, offset_b);
        const double s = affinity(shape_error(a, b), location, alpha, scale);
        if (s > acceptance(a, b, alpha, scale, kMove, kResize)) continue;
        ++accepted;
        const double d = point_distance(match_point(a, offset_a, aligned, alpha, scale),
                                        match_point(b, offset_b, aligned, alpha, scale));
        INFO("aligned " << aligned << " alpha " << alpha << " S " << s << " distance " << d);
        CHECK(d <= search_radius(a, alpha, scale, kMove, kResize) * (1 + 1e-12));
        CHECK(d <= search_radius(b, alpha, scale, kMove, kResize) * (1 + 1e-12));
      }
    }
  }
  CHECK(accepted > 1000);  // the check above saw enough accepted pairs to mean something
}

TEST_CASE("shape_error: eq. 2, the distance of the PCA extents", "[analysis]") {
  Component a, b;
  a.extents = {3, 2, 1};
  b.extents = {3, 2, 1};
  CHECK(shape_error(a, b) == 0);
  b.extents = {3, 6, 4};
  CHECK(shape_error(a, b) == Approx(5));
  CHECK(location_error(Vec3(3, 4, 0), Vec3(0, 0, 5)) == Approx(0));  // eq. 3 is rotation-blind
  CHECK(location_error_aligned(Vec3(3, 4, 0), Vec3(0, 0, 5), Vec3::Zero(), Vec3(0, 0, 2)) ==
        Approx(0.5 * (std::sqrt(50.0) + 2)));
  CHECK(affinity(5, 1, 0.3, 10) == Approx((0.3 * 5 + 0.7 * 1) / 10));
}
