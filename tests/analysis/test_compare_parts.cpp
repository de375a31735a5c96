// compare_parts on single parts whose change is known by construction.
#include <Eigen/Geometry>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "analysis/compare_parts.hpp"
#include "analysis/make_keyframe.hpp"
#include "support/mesh_builders.hpp"

using namespace meshlog;
using namespace meshlog::test;

namespace {

PartComparison compare(const Mesh& before, const Mesh& after, double tolerance = 1e-4) {
  const Keyframe a = make_keyframe(before);
  const Keyframe b = make_keyframe(after);
  REQUIRE(a.components.size() >= 1);
  REQUIRE(b.components.size() >= 1);
  CompareOptions options;
  options.tolerance = tolerance;
  return compare_parts(a.surface(0), a.components[0], b.surface(0), b.components[0], options);
}

}  // namespace

TEST_CASE("compare_parts: the same triangles in another order are the same part", "[analysis]") {
  const Mesh before = box({1, 2, 3}, {4, 2, 1});
  Mesh after = before;
  std::reverse(after.triangles.begin(), after.triangles.end());
  for (auto& t : after.triangles) std::rotate(t.begin(), t.begin() + 1, t.end());  // same winding
  const PartComparison same = compare(before, after);
  CHECK(same.identical);

  // As a triangle soup (STL), reordered the same way: still the same triangles once welded.
  Mesh soup_after = soup(after);
  CHECK(compare(soup(before), soup_after).identical);

  // One corner moved by far more than the tolerance: not the same triangles any more.
  Mesh dented = after;
  dented.positions[0] += Vec3(0.3, 0.2, 0.1);
  const PartComparison changed = compare(before, dented);
  CHECK(!changed.identical);
  CHECK(!changed.same_shape);
}

TEST_CASE("compare_parts: a moved copy is a move, a turned copy a turn about its centre",
          "[analysis]") {
  const Mesh before = box({0, 0, 0}, {4, 2, 1});
  const PartComparison moved = compare(before, transform(before, Eigen::Matrix3d::Identity(),
                                                         Vec3(-30, 40, 0)));
  CHECK(!moved.identical);
  CHECK(moved.same_shape);
  CHECK((moved.translation - Vec3(-30, 40, 0)).norm() < 1e-9);
  CHECK(moved.degrees == 0);

  // Turned 90° about z in place: no move, a turn of 90° about ±z.
  const Eigen::Matrix3d quarter =
      Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ()).toRotationMatrix();
  const PartComparison turned = compare(before, transform(before, quarter));
  CHECK(turned.same_shape);
  CHECK(turned.translation.norm() < 1e-9);
  CHECK(turned.degrees == Approx(90).margin(1e-6));
  CHECK(std::abs(turned.axis.z()) == Approx(1).margin(1e-9));
  CHECK(turned.size_after.x() == Approx(2));
  CHECK(turned.size_after.y() == Approx(4));
}
