#include "io/read_obj.hpp"

#include <catch2/catch.hpp>

#include "io/model_bytes.hpp"

namespace meshlog {
namespace {

using Tri = std::array<uint32_t, 3>;

TEST_CASE("read_obj: cube quads are fan-triangulated from their first corner", "[io]") {
  // Each quad a b c d must become (a b c) and (a c d), in file order.
  test::Cube cube = test::box_cube();
  LoadResult r = read_obj(test::cube_obj(cube));
  REQUIRE(r.ok());
  CHECK(r.mesh.format == "obj");
  CHECK(r.mesh.positions == cube.corners);
  CHECK(r.mesh.triangles == test::fan_triangles(cube));
  CHECK(r.mesh.names.empty());
  CHECK(r.mesh.triangle_names.empty());
}

TEST_CASE("read_obj: every corner form and negative indices resolve to the same vertices", "[io]") {
  // Four faces name the same triangle 1 2 3 in the v, v/vt, v//vn and v/vt/vn forms, with
  // absolute and relative (-3 = third most recent vertex) indices; a pentagon fans into three.
  std::string text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n"
      "f 1 2 3\n"
      "f -3/1 -2/2 -1/3\n"
      "f 1//1 2//1 3//1\n"
      "f -3/1/1 2/2/1 -1/3/1\n"
      "v 1 1 0\nv 0.5 2 0\n"
      "f 1 2 4 5 3\n";
  LoadResult r = read_obj(text);
  REQUIRE(r.ok());
  REQUIRE(r.mesh.positions.size() == 5);
  CHECK(r.mesh.positions[4] == Vec3(0.5, 2, 0));
  std::vector<Tri> expected = {{0, 1, 2}, {0, 1, 2}, {0, 1, 2}, {0, 1, 2},
                               {0, 1, 3}, {0, 3, 4}, {0, 4, 2}};
  CHECK(r.mesh.triangles == expected);
}

TEST_CASE("read_obj: o and g name the faces that follow, deduplicated", "[io]") {
  // The face before any o/g gets "default"; `g` without a name is also "default"; "wheel" is
  // used twice and must appear once in names.
  std::string text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
      "f 1 2 3\n"
      "o wheel\nf 1 2 3\n"
      "g body panel\nf 1 2 3\nf 1 2 3\n"
      "o wheel\nf 1 2 3\n"
      "g\nf 1 2 3\n";
  LoadResult r = read_obj(text);
  REQUIRE(r.ok());
  REQUIRE(r.mesh.names == std::vector<std::string>{"wheel", "body panel", "default"});
  CHECK(r.mesh.triangle_names == std::vector<uint32_t>{2, 0, 1, 1, 0, 2});
}

TEST_CASE("read_obj: unsupported statements, comments and CRLF are skipped", "[io]") {
  // None of these carry positions or faces; a reader that tripped on them would lose models.
  std::string text =
      "# exported\r\nmtllib a.mtl\r\nv 0 0 0 1\r\nv 1 0 0 1\r\nv 0 1 0 1 \r\nvt 0 0\r\n"
      "vn 0 0 1\r\nvp 0.5\r\ns off\r\nusemtl red\r\nl 1 2\r\np 1\r\ncurv 0 1 1 2\r\n"
      "f 1 2 3 # trailing comment\r\n";
  LoadResult r = read_obj(text);
  REQUIRE(r.ok());
  CHECK(r.mesh.positions.size() == 3);
  CHECK(r.mesh.triangles == std::vector<Tri>{{0, 1, 2}});
}

TEST_CASE("read_obj: backslash continues a statement on the next line", "[io]") {
  std::string text = "v 0 0 0\nv 1 0 \\\n 0\nv 0 1 0\nf 1 2 \\\n3\nf 1 2 x\n";
  LoadResult r = read_obj(text);
  // The last face is bad, and its line number must count the continued lines.
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error, Catch::StartsWith("obj: line 7:"));
  LoadResult good = read_obj(text.substr(0, text.size() - 8));
  REQUIRE(good.ok());
  CHECK(good.mesh.positions[1] == Vec3(1, 0, 0));
  CHECK(good.mesh.triangles == std::vector<Tri>{{0, 1, 2}});
}

TEST_CASE("read_obj: face index out of range names line and vertex count", "[io]") {
  test::Cube cube = test::box_cube();
  std::string text = test::cube_obj(cube);  // 1 comment line, 8 v lines, 6 f lines
  text += "f 1 2 9\n";                      // line 16
  LoadResult r = read_obj(text);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error == "obj: line 16: face index 9 out of range (8 vertices)");
  CHECK(r.mesh.triangles.empty());
}

TEST_CASE("read_obj: relative index reaching before the first vertex is an error", "[io]") {
  LoadResult r = read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error == "obj: line 4: face index -4 out of range (3 vertices)");
}

TEST_CASE("read_obj: face index zero is an error", "[io]") {
  LoadResult r = read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error, Catch::StartsWith("obj: line 4: face index 0"));
}

TEST_CASE("read_obj: non-finite or malformed coordinates name their line", "[io]") {
  LoadResult nan = read_obj("v 0 0 0\nv nan 0 0\n");
  REQUIRE_FALSE(nan.ok());
  CHECK(nan.error == "obj: line 2: non-finite vertex coordinate");
  LoadResult bad = read_obj("v 0 0 0\n\nv 1 0\n");
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.error, Catch::StartsWith("obj: line 3:"));
  LoadResult junk = read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3abc\n");
  REQUIRE_FALSE(junk.ok());
  CHECK_THAT(junk.error, Catch::StartsWith("obj: line 4: bad face corner"));
}

TEST_CASE("read_obj: face with fewer than three corners is an error", "[io]") {
  LoadResult r = read_obj("v 0 0 0\nv 1 0 0\nf 1 2\n");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error == "obj: line 3: face has 2 corners, needs 3");
}

TEST_CASE("read_obj: the first pass reserves exactly what the parse fills", "[io]") {
  // Triangles, a quad, a pentagon, corners separated by tabs and runs of blanks, a trailing blank,
  // CRLF, "v/vt/vn" corners, a comment after a face and names: the counts must come out exact,
  // since the buffers are reserved once (a short count would regrow them, a long one waste).
  const std::string text =
      "o a\r\nv 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nv 1 1 0\r\nv 2 2 0\r\n"
      "f 1 2 3\r\n"
      "f\t1/1/1   2/2/2\t\t4/4/4 3//3 \r\n"
      "g b\n"
      "f  1 2 4 5 3   # five corners\n"
      "f 1 2 3";
  LoadResult r = read_obj(text);
  REQUIRE(r.ok());
  CHECK(r.mesh.positions.size() == 5);
  CHECK(r.mesh.positions.capacity() == 5);
  CHECK(r.mesh.triangles.size() == 1 + 2 + 3 + 1);
  CHECK(r.mesh.triangles.capacity() == r.mesh.triangles.size());
  CHECK(r.mesh.triangle_names.capacity() == r.mesh.triangles.size());
}

}  // namespace
}  // namespace meshlog
