#include <catch2/catch.hpp>

#include "analysis/make_keyframe.hpp"
#include "support/mesh_builders.hpp"

using namespace meshlog;

TEST_CASE("make_keyframe: an empty mesh gives an empty keyframe", "[analysis]") {
  const Keyframe frame = make_keyframe(Mesh{});
  CHECK(frame.components.empty());
  CHECK(frame.polygons == 0);
  CHECK(frame.groups == 0);
  CHECK(frame.scale == 0);
}

TEST_CASE("make_keyframe: only degenerate triangles give an empty keyframe", "[analysis]") {
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 0, 1}, {0, 1, 7}};  // collinear, repeated, out of range
  const Keyframe frame = make_keyframe(mesh);
  CHECK(frame.components.empty());
  CHECK(frame.polygons == 0);
  CHECK(frame.scale == 0);
}

TEST_CASE("make_keyframe: a table splits into its parts", "[analysis]") {
  // A 2 x 1 x 0.1 top, four legs hanging below it (outside its box: roots) and a thin coaster
  // inside the top's box (its child). Legs are one self-similarity group.
  Mesh table = test::box({0, 0, 1}, {2, 1, 0.1});
  for (double x : {-0.9, 0.9})
    for (double y : {-0.4, 0.4}) test::append(table, test::box({x, y, 0.5}, {0.1, 0.1, 1}));
  test::append(table, test::box({0, 0, 1}, {0.2, 0.2, 0.05}));  // a coaster inside the top
  const Keyframe frame = make_keyframe(test::soup(table));      // as an STL would store it
  REQUIRE(frame.components.size() == 6);
  CHECK(frame.polygons == 72);
  CHECK(frame.groups == 3);
  CHECK(frame.bbox_min.isApprox(Vec3(-1, -0.5, 0)));
  CHECK(frame.bbox_max.isApprox(Vec3(1, 0.5, 1.05)));
  CHECK(frame.scale == Approx(Vec3(2, 1, 1.05).norm()));
  const Component& top = frame.components[0];
  CHECK(top.polygons == 12);
  CHECK(top.extents.isApprox(Vec3(2, 1, 0.1)));
  CHECK(top.area == Approx(2 * (2 * 1 + 2 * 0.1 + 1 * 0.1)));
  CHECK(top.parent == -1);
  for (int leg = 1; leg <= 4; ++leg) {
    CHECK(frame.components[leg].parent == -1);
    CHECK(frame.components[leg].group == 1);
  }
  CHECK(frame.components[5].parent == 0);
  CHECK(frame.components[2].centroid.isApprox(Vec3(-0.9, 0.4, 0.5)));
}

TEST_CASE("make_keyframe: a component takes its majority name", "[analysis]") {
  Mesh mesh;
  test::append(mesh, test::unit_cube(), "cube");
  test::append(mesh, test::box({5, 0, 0}, {1, 1, 1}), "left");
  // The second cube: 12 triangles "left"; relabel 7 of them "right" (majority right), the third
  // cube splits 6/6 between "b" and "a", and the lower name index wins the tie.
  mesh.names.push_back("right");
  for (int f = 12; f < 19; ++f) mesh.triangle_names[f] = 2;
  test::append(mesh, test::box({10, 0, 0}, {1, 1, 1}), "b");
  test::append(mesh, Mesh{}, "a");
  const auto b = static_cast<uint32_t>(mesh.names.size() - 2), a = b + 1;
  REQUIRE(mesh.names[b] == "b");
  REQUIRE(mesh.names[a] == "a");
  for (int f = 24; f < 30; ++f) mesh.triangle_names[f] = a;
  const Keyframe frame = make_keyframe(mesh);
  REQUIRE(frame.components.size() == 3);
  CHECK(frame.names == mesh.names);
  CHECK(frame.components[0].name == 0);
  CHECK(frame.components[1].name == 2);
  CHECK(frame.components[2].name == static_cast<int32_t>(b));
}

TEST_CASE("make_keyframe: without names every component is unnamed", "[analysis]") {
  Mesh mesh = test::unit_cube();
  test::append(mesh, test::box({5, 0, 0}, {1, 1, 1}));
  const Keyframe frame = make_keyframe(mesh);
  REQUIRE(frame.components.size() == 2);
  for (const Component& c : frame.components) CHECK(c.name == -1);
}

TEST_CASE("make_keyframe: degenerate triangles are not counted", "[analysis]") {
  Mesh mesh = test::unit_cube();
  mesh.triangles.push_back({0, 0, 1});
  mesh.triangles.push_back({0, 1, 1});
  const Keyframe frame = make_keyframe(mesh);
  REQUIRE(frame.components.size() == 1);
  CHECK(frame.polygons == 12);
  CHECK(frame.components[0].polygons == 12);
  CHECK(frame.components[0].area == Approx(6));
}
