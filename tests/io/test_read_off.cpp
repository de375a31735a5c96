#include "io/read_off.hpp"

#include <catch2/catch.hpp>

#include "io/model_bytes.hpp"

namespace meshlog {
namespace {

TEST_CASE("read_off: cube quads are fan-triangulated", "[io]") {
  test::Cube cube = test::box_cube();
  LoadResult r = read_off(test::cube_off(cube));
  REQUIRE(r.ok());
  CHECK(r.mesh.format == "off");
  CHECK(r.mesh.positions == cube.corners);
  CHECK(r.mesh.triangles == test::fan_triangles(cube));
}

TEST_CASE("read_off: COFF colours, counts on the header line and comments are skipped", "[io]") {
  // COFF puts RGBA after each vertex; faces may carry a colour after their indices; the counts
  // may share the header line.
  std::string text =
      "COFF 4 2 0 # a square\n"
      "0 0 0 255 0 0 255\n1 0 0 255 0 0 255\n# between vertices\n1 1 0 0 255 0 255\n"
      "0 1 0 0 0 255 255\n"
      "3 0 1 2 0.5 0.5 0.5\n\n3 0 2 3\n";
  LoadResult r = read_off(text);
  REQUIRE(r.ok());
  CHECK(r.mesh.positions == std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  CHECK(r.mesh.triangles == std::vector<std::array<uint32_t, 3>>{{0, 1, 2}, {0, 2, 3}});
}

TEST_CASE("read_off: face index out of range names the line", "[io]") {
  LoadResult r = read_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error == "off: line 6: face index 7 out of range (3 vertices)");
}

TEST_CASE("read_off: gigantic counts fail before allocating", "[io]") {
  LoadResult r = read_off("OFF\n1000000000000 1 0\n0 0 0\n");
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error, Catch::StartsWith("off: line 3:") && Catch::Contains("1000000000000"));
  LoadResult faces = read_off("OFF\n3 4000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  REQUIRE_FALSE(faces.ok());
  CHECK_THAT(faces.error, Catch::Contains("4000000000 faces"));
}

TEST_CASE("read_off: non-finite coordinate, 4OFF and binary OFF are errors", "[io]") {
  LoadResult nan = read_off("OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n");
  CHECK(nan.error == "off: line 4: non-finite vertex coordinate");
  CHECK_THAT(read_off("4OFF\n1 0 0\n0 0 0 0\n").error, Catch::Contains("unsupported OFF"));
  CHECK_THAT(read_off("OFF BINARY\n").error, Catch::Contains("binary OFF"));
}

}  // namespace
}  // namespace meshlog
