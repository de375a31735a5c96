#include <catch2/catch.hpp>

#include "analysis/part_hierarchy.hpp"
#include "analysis/pca_box.hpp"
#include "support/mesh_builders.hpp"

using namespace meshlog;

namespace {

Component part(const Mesh& mesh) {
  const PcaBox box = pca_box(mesh.positions, mesh.triangles);
  Component c;
  c.polygons = static_cast<uint32_t>(mesh.triangles.size());
  c.area = box.area;
  c.centroid = box.centroid;
  c.axes = box.axes;
  c.extents = box.extents;
  c.box_center = box.box_center;
  c.volume = box.volume;
  return c;
}

constexpr double kTolerance = 1e-6;

}  // namespace

TEST_CASE("part_hierarchy: small boxes inside a big one get it as parent", "[analysis]") {
  const std::vector<Component> parts = {
      part(test::box({1, 1, 1}, {0.5, 0.5, 0.5})),
      part(test::box({0, 0, 0}, {10, 10, 10})),
      part(test::box({-3, 2, 3}, {1, 2, 1}, test::random_rotation(3))),  // any turn fits
      part(test::box({20, 0, 0}, {1, 1, 1})),                            // outside: a root
      part(test::box({4.9, 0, 0}, {1, 1, 1})),  // sticks out of the big box: a root
  };
  CHECK(part_hierarchy(parts, kTolerance) == std::vector<int32_t>{1, -1, 1, -1, -1});
}

TEST_CASE("part_hierarchy: the parent is the largest container, not the nearest", "[analysis]") {
  // Nested smallest -> largest: the paper's forest is one level deep, so every part hangs from
  // the largest box that contains it.
  const std::vector<Component> parts = {
      part(test::box({0, 0, 0}, {1, 1, 1})),
      part(test::box({0, 0, 0}, {3, 3, 3})),
      part(test::box({0, 0, 0}, {9, 9, 9})),
  };
  CHECK(part_hierarchy(parts, kTolerance) == std::vector<int32_t>{2, 2, -1});
}

TEST_CASE("part_hierarchy: a rotated container holds only what is inside its own box",
          "[analysis]") {
  // A 10x1x1 bar turned 45 degrees about z: a cube on its diagonal is inside; a cube at the
  // corner of its axis-aligned bounds is not.
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(EIGEN_PI / 4, Vec3::UnitZ()).toRotationMatrix();
  const std::vector<Component> parts = {
      part(test::box({0, 0, 0}, {10, 1, 1}, turn)),
      part(test::box({2, 2, 0}, {0.2, 0.2, 0.2})),
      part(test::box({3, -3, 0}, {0.2, 0.2, 0.2})),
  };
  CHECK(part_hierarchy(parts, kTolerance) == std::vector<int32_t>{-1, 0, -1});
}

TEST_CASE("part_hierarchy: a flat plate contains a flat decal", "[analysis]") {
  // Both boxes have d = 0 and volume 0: containment needs the tolerance, rank falls to area.
  const std::vector<Component> parts = {
      part(test::transform(test::grid(0.5, 0.5), Eigen::Matrix3d::Identity(), {1, 1, 0})),
      part(test::grid(4, 4, 2, 2)),
      part(test::transform(test::grid(0.5, 0.5), Eigen::Matrix3d::Identity(), {-1, 1, 0.5})),
  };
  CHECK(parts[1].volume == 0);
  CHECK(part_hierarchy(parts, kTolerance) == std::vector<int32_t>{1, -1, -1});
}

TEST_CASE("part_hierarchy: identical coincident boxes are both roots", "[analysis]") {
  const std::vector<Component> parts = {part(test::unit_cube()), part(test::unit_cube())};
  CHECK(part_hierarchy(parts, kTolerance) == std::vector<int32_t>{-1, -1});
}

TEST_CASE("part_hierarchy: thousands of parts in a grid of rooms", "[analysis]") {
  // 10 rooms of 10^3, each with 20 x 20 x 5 small cubes inside, and a tiny cube between rooms:
  // every cube's parent is its room, rooms and the strays are roots.
  std::vector<Component> parts;
  std::vector<int32_t> expected;
  for (int room = 0; room < 10; ++room) {
    const Vec3 origin(20.0 * room, 0, 0);
    const auto room_index = static_cast<int32_t>(parts.size());
    parts.push_back(part(test::box(origin, {10, 10, 10})));
    expected.push_back(-1);
    const Component cube = part(test::box({0, 0, 0}, {0.2, 0.2, 0.2}));
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j)
        for (int k = 0; k < 5; ++k) {
          Component c = cube;
          c.box_center = origin + Vec3(-4.75 + 0.5 * i, -4.75 + 0.5 * j, -4 + 2.0 * k);
          parts.push_back(c);
          expected.push_back(room_index);
        }
    Component stray = cube;
    stray.box_center = origin + Vec3(10, 0, 0);
    parts.push_back(stray);
    expected.push_back(-1);
  }
  CHECK(part_hierarchy(parts, kTolerance) == expected);
}
