// compare_parts on single parts whose change is known by construction.
#include <Eigen/Geometry>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "analysis/compare_parts.hpp"
#include "analysis/make_keyframe.hpp"
#include "subdivide_midpoints.hpp"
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

namespace {

// An uneven, tilted body: an ellipsoid turned off the model's axes with a bump on one side, so
// its area centroid is not its box centre and its PCA axes are not the model's.
Mesh uneven_body() {
  Mesh body = icosphere({0, 0, 0}, 1, 3);
  const Eigen::Matrix3d tilt = random_rotation(7);
  for (Vec3& p : body.positions) {
    Vec3 q(3 * p.x(), 1.2 * p.y(), 0.6 * p.z());
    if (p.x() > 0.6) q.x() += 1.5 * (p.x() - 0.6);  // the bump
    p = tilt * q + Vec3(5, -2, 1);
  }
  return body;
}

// `mesh` with x_k -> fixed_k + factor_k (x_k - fixed_k) on each model axis k, then moved.
Mesh scaled(Mesh mesh, const Vec3& fixed, const Vec3& factor, const Vec3& move = Vec3::Zero()) {
  for (Vec3& p : mesh.positions) p = fixed + factor.cwiseProduct(p - fixed) + move;
  return mesh;
}

Vec3 box_size(const Mesh& mesh) {
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  for (const Vec3& p : mesh.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return hi - lo;
}

// `mesh` with every triangle split in four at its edge midpoints: the same surface, another
// triangulation.
Mesh split_in_four(const Mesh& mesh) {
  PartGeometry split = subdivide_midpoints({mesh.positions, mesh.triangles});
  Mesh out;
  out.positions = std::move(split.positions);
  out.triangles = std::move(split.triangles);
  return out;
}

}  // namespace

// Issue 7: a part stretched along one axis changed size and did not move or turn, although its
// centroid shifts and every rigid fit of it turns or shifts it.
TEST_CASE("compare_parts: a part stretched along an axis is a size change, not a move or a turn",
          "[analysis]") {
  const Mesh before = uneven_body();
  const Vec3 size = box_size(before);
  const double tolerance = 1e-3;
  auto no_motion = [](const PartComparison& c) {
    CHECK(c.translation.norm() == 0);
    CHECK(c.degrees == 0);
  };
  SECTION("about its centroid") {
    const Vec3 centre = make_keyframe(before).components[0].centroid;
    const PartComparison c = compare(before, scaled(before, centre, {1.4, 1, 1}), tolerance);
    CHECK(!c.same_shape);
    no_motion(c);
    CHECK(c.size_before.x() == Approx(size.x()));
    CHECK(c.size_after.x() == Approx(1.4 * size.x()));
    CHECK(c.size_after.y() == Approx(size.y()));
  }
  SECTION("from its lowest point up (an extrusion that keeps the bottom face)") {
    Vec3 bottom = before.positions[0];
    for (const Vec3& p : before.positions) bottom = p.z() < bottom.z() ? p : bottom;
    no_motion(compare(before, scaled(before, bottom, {1, 1, 1.3}), tolerance));
    no_motion(compare(before, scaled(before, bottom, {1, 1, 0.7}), tolerance));
  }
  SECTION("in another triangulation") {
    const Vec3 centre = make_keyframe(before).components[0].centroid;
    const PartComparison c =
        compare(before, split_in_four(scaled(before, centre, {1, 0.75, 1})), tolerance);
    no_motion(c);
    CHECK(c.size_after.y() == Approx(0.75 * size.y()));
  }
  SECTION("and moved: the move along the axes it kept") {
    const Vec3 centre = make_keyframe(before).components[0].centroid;
    const PartComparison c =
        compare(before, scaled(before, centre, {1.4, 1, 1}, Vec3(0, 2.5, -1)), tolerance);
    CHECK((c.translation - Vec3(0, 2.5, -1)).norm() < 1e-9);
    CHECK(c.degrees == 0);
  }
  SECTION("scaled alike on every axis and moved: the centroid's move, no turn") {
    const Vec3 centre = make_keyframe(before).components[0].centroid;
    const PartComparison c =
        compare(before, scaled(before, centre, {0.6, 0.6, 0.6}, Vec3(0.3, -0.2, 0.1)), tolerance);
    CHECK((c.translation - Vec3(0.3, -0.2, 0.1)).norm() < 1e-6);
    CHECK(c.degrees == 0);
  }
}

TEST_CASE(
    "compare_parts: the verdict stops at the first point beyond the tolerance; check's "
    "distance is the largest",
    "[analysis]") {
  // A sphere redrawn in another triangulation, with a cap pushed out by 0.2: its largest
  // distance is the cap's tip, at a vertex (every vertex is measured below 4,096).
  const Mesh before = icosphere({0, 0, 0}, 1, 3);
  Mesh after = split_in_four(before);
  for (Vec3& p : after.positions)
    if (p.x() > 0.9) p.x() += 0.2;
  const Keyframe a = make_keyframe(before), b = make_keyframe(after),
                 same = make_keyframe(split_in_four(before));
  CompareOptions quick;
  quick.tolerance = 1e-3;
  quick.regions = false;
  CompareOptions exact = quick;
  exact.exact_distance = true;
  auto run = [&](const Keyframe& to, const CompareOptions& options) {
    return compare_parts(a.surface(0), a.components[0], to.surface(0), to.components[0], options);
  };
  const PartComparison whole = run(b, exact), first = run(b, quick);
  CHECK(!whole.same_shape);
  CHECK(!first.same_shape);
  CHECK(whole.distance == Approx(0.2).margin(0.01));
  CHECK(first.distance > quick.tolerance);
  CHECK(first.distance <= whole.distance);
  // The same surface: within the tolerance either way; the verdict alone measures nothing.
  const PartComparison same_whole = run(same, exact), same_first = run(same, quick);
  CHECK(same_whole.same_shape);
  CHECK(same_first.same_shape);
  CHECK(same_whole.distance <= quick.tolerance);
  CHECK(same_first.distance == 0);
}
