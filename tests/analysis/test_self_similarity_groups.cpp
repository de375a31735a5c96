#include <catch2/catch.hpp>

#include "analysis/make_keyframe.hpp"
#include "analysis/self_similarity_groups.hpp"
#include "support/mesh_builders.hpp"

using namespace meshlog;

namespace {

Component sized(const Vec3& extents, double area) {
  Component c;
  c.extents = extents;
  c.area = area;
  return c;
}

}  // namespace

TEST_CASE("self_similarity_groups: four identical legs form one group", "[analysis]") {
  // A table: the top is written first, then four translated legs, one of them rotated about its
  // own axis (same shape), then a leg 1% longer (a different part).
  Mesh table = test::box({0, 0, 1}, {2, 1, 0.1});
  for (double x : {-0.9, 0.9})
    for (double y : {-0.4, 0.4}) test::append(table, test::box({x, y, 0.5}, {0.1, 0.1, 1}));
  test::append(table, test::box({3, 0, 0.5}, {0.1, 0.1, 1}, test::random_rotation(7)));
  test::append(table, test::box({5, 0, 0.5}, {0.1, 0.1, 1.01}));
  const Keyframe frame = make_keyframe(table);
  REQUIRE(frame.components.size() == 7);
  std::vector<uint32_t> groups;
  for (const Component& c : frame.components) groups.push_back(c.group);
  CHECK(groups == std::vector<uint32_t>{0, 1, 1, 1, 1, 1, 2});
  CHECK(frame.groups == 3);
}

TEST_CASE("self_similarity_groups: a cube and a sphere with the same box differ", "[analysis]") {
  // The box test alone (eq. 2) cannot tell them apart; the area can.
  const Keyframe sphere = make_keyframe(test::icosphere({0, 0, 0}, 1, 3));
  REQUIRE(sphere.components.size() == 1);
  const Component& ball = sphere.components[0];
  const Component cube = sized(
      ball.extents, 2 * (ball.extents[0] * ball.extents[1] + ball.extents[1] * ball.extents[2] +
                         ball.extents[0] * ball.extents[2]));
  CHECK((cube.extents - ball.extents).norm() == 0);
  CHECK_FALSE(self_similar(ball, cube, 1e-5));
  const std::vector<Component> parts = {ball, cube, ball};
  const Groups groups = self_similarity_groups(parts, 1e-5);
  CHECK(groups.group == std::vector<uint32_t>{0, 1, 0});
  CHECK(groups.count == 2);
}

TEST_CASE("self_similarity_groups: the tolerance is relative to the part size", "[analysis]") {
  const double area = 2 * (4 * 2 + 2 * 1 + 4 * 1);
  const std::vector<Component> parts = {
      sized({4, 2, 1}, area),
      sized({4 * (1 + 2e-5), 2, 1}, area),    // float noise: same
      sized({4 * (1 + 1e-3), 2, 1}, area),    // 0.1 percent: different
      sized({400, 200, 100}, area * 1e4),     // a scaled copy: different
      sized({400.01, 200, 100}, area * 1e4),  // 2e-5 of its size: same as the one before
  };
  const Groups groups = self_similarity_groups(parts, 1e-6);
  CHECK(groups.group == std::vector<uint32_t>{0, 0, 1, 2, 2});
  CHECK(groups.count == 3);
}

TEST_CASE("self_similarity_groups: tiny parts fall under the absolute tolerance", "[analysis]") {
  // Below epsilon * scale, sizes are equal, whatever their ratio.
  const std::vector<Component> parts = {sized({1e-7, 1e-7, 0}, 1e-14),
                                        sized({3e-7, 1e-7, 0}, 3e-14), sized({1, 1, 0}, 1)};
  CHECK(self_similarity_groups(parts, 1e-5).group == std::vector<uint32_t>{0, 0, 1});
}

TEST_CASE("self_similarity_groups: many rotated copies are one group", "[analysis]") {
  // 3000 copies of a box, each with its own rotation (float-level differences in the extents),
  // interleaved with 3000 copies of a flat plate: exactly two groups.
  Mesh scene;
  for (uint64_t i = 0; i < 3000; ++i) {
    test::append(scene, test::box({3.0 * (i % 60), 3.0 * (i / 60), 0}, {1, 0.5, 0.25},
                                  test::random_rotation(i)));
    test::append(scene, test::transform(test::grid(1, 0.5), Eigen::Matrix3d::Identity(),
                                        {3.0 * (i % 60), 3.0 * (i / 60), 5}));
  }
  const Keyframe frame = make_keyframe(scene);
  REQUIRE(frame.components.size() == 6000);
  CHECK(frame.groups == 2);
  for (size_t i = 0; i < frame.components.size(); ++i) CHECK(frame.components[i].group == i % 2);
}
