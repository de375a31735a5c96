#include <catch2/catch.hpp>

#include "analysis/connected_components.hpp"
#include "support/mesh_builders.hpp"

using namespace meshlog;

TEST_CASE("connected_components: two disjoint cubes are two components", "[analysis]") {
  Mesh mesh = test::box({5, 0, 0}, {1, 1, 1});
  test::append(mesh, test::unit_cube());
  const Components parts = connected_components(mesh.positions, mesh.triangles);
  CHECK(parts.count == 2);
  // Numbered by first triangle: the cube written first is component 0.
  for (size_t f = 0; f < 12; ++f) CHECK(parts.triangle_component[f] == 0);
  for (size_t f = 12; f < 24; ++f) CHECK(parts.triangle_component[f] == 1);
}

TEST_CASE("connected_components: degenerate triangles join nothing and count nowhere",
          "[analysis]") {
  Mesh mesh = test::unit_cube();
  test::append(mesh, test::box({4, 0.5, 0.5}, {1, 1, 1}));
  // Corner 0 of the first cube is (0,0,0), corner 0 of the second is (3.5,0,0): their exact
  // midpoint makes a zero-area triangle that touches both cubes.
  mesh.positions.push_back({1.75, 0, 0});
  const auto mid = static_cast<uint32_t>(mesh.positions.size() - 1);
  mesh.triangles.push_back({0, 8, mid});
  mesh.triangles.push_back({0, 0, 8});    // repeated index
  mesh.triangles.push_back({0, 8, 999});  // index out of range: untrusted input
  const Components parts = connected_components(mesh.positions, mesh.triangles);
  CHECK(parts.count == 2);
  CHECK(parts.triangle_component[24] == -1);
  CHECK(parts.triangle_component[25] == -1);
  CHECK(parts.triangle_component[26] == -1);
  CHECK(is_degenerate(mesh.positions, mesh.triangles[24]));
  CHECK_FALSE(is_degenerate(mesh.positions, mesh.triangles[0]));
}

TEST_CASE("connected_components: a bridge triangle joins two parts", "[analysis]") {
  Mesh mesh = test::unit_cube();
  test::append(mesh, test::box({4, 0.5, 0.5}, {1, 1, 1}));
  mesh.triangles.push_back({0, 8, 2});  // two corners of cube 1 and one of cube 2, non-flat
  const Components parts = connected_components(mesh.positions, mesh.triangles);
  CHECK(parts.count == 1);
  for (int32_t c : parts.triangle_component) CHECK(c == 0);
}

TEST_CASE("connected_components: an isolated degenerate triangle makes no component",
          "[analysis]") {
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  const std::vector<std::array<uint32_t, 3>> triangles = {{0, 1, 2}};
  const Components parts = connected_components(points, triangles);
  CHECK(parts.count == 0);
  CHECK(parts.triangle_component == std::vector<int32_t>{-1});
}
