#include "io/read_obj.hpp"

#include <catch2/catch.hpp>
#include <random>
#include <string>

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

// The result of a read cut into `pieces` pieces must be the serial one, error text included.
void require_same_as_serial(const std::string& text, size_t pieces) {
  INFO("pieces " << pieces << ", text:\n" << text);
  const LoadResult serial = read_obj(text, 1);
  const LoadResult cut = read_obj(text, pieces);
  REQUIRE(cut.error == serial.error);
  CHECK(cut.mesh.format == serial.mesh.format);
  CHECK(cut.mesh.positions == serial.mesh.positions);
  CHECK(cut.mesh.triangles == serial.mesh.triangles);
  CHECK(cut.mesh.triangle_names == serial.mesh.triangle_names);
  CHECK(cut.mesh.names == serial.mesh.names);
}

TEST_CASE("read_obj: pieces read in parallel give the serial result", "[io]") {
  // Each text puts something at every line a cut may fall on: relative indices reaching back
  // over earlier pieces, names used again after other names, faces before the first name,
  // continued lines (which must not be cut), comments and errors late in the file.
  const std::vector<std::string> texts = {
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nv 1 1 0\nf -1 -2 -3\nf -4 2 4\n",
      "f 1 2 3\nv 0 0 0\n",                                    // before any vertex
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\ng a\nf 1 2 3\no b\nf 3 2 1\ng a\nf 2 3 1\ng\n"
      "f 1 3 2\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 \\\n 0\nf 1 2 \\\n3\nf 1 \\\n 2\\\n3 \\  \n\nf 1 2 3\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 \\\nv 4 5 6\nf 1 2 3\n",  // continued into a v line
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 # a comment \\\nv 1 2 3\nf 1 2 4\n",
      "o \\\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\ng\\\nf 1 2 3\n",
      "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1/1/1 2//2 3/3\r\nvt 0 0\r\nf -3 -2 -1\r\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\nf 1 2 5\n",   // the first error wins
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nv 1 1 0\nf 1 2 -5\nv 0 0 1\nf 1 2 -6\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nv nan 0 0\nf 1 2 3\nf 1 2\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\nf 1 2 3\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9223372036854775808\n",
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 3abc\nv 1 1",   // truncated at the end
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 3\\\\\nf 3 2 1\n",
      "\x01\xff\nv\nf\n\\\n\\\\\no\ng\n#\nv 0 0 0\n  \t\n",
  };
  for (const std::string& text : texts)
    for (size_t pieces = 2; pieces <= 9; ++pieces) require_same_as_serial(text, pieces);
}

TEST_CASE("read_obj: random statements read in pieces give the serial result", "[io]") {
  // Fixed seeds; lines drawn from the statements OBJ allows and from ones it refuses, so both the
  // meshes and the errors are compared. Most texts are valid, to compare meshes, not only errors.
  for (uint32_t seed = 1; seed <= 300; ++seed) {
    std::mt19937 rng(seed);
    auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<uint32_t>(n)); };
    const bool hostile = seed % 4 == 0;
    std::string text;
    int vertices = 0;
    const int lines = 5 + pick(60);
    for (int l = 0; l < lines; ++l) {
      const int kind = pick(hostile ? 12 : 9);
      if (kind <= 2 || vertices < 3) {
        text += fmt::format("v {} {} {}{}", pick(7), pick(5) * 0.25, -pick(3),
                            pick(5) == 0 ? " \\\n" : "\n");
        ++vertices;
      } else if (kind <= 5) {
        text += "f";
        const int corners = 3 + pick(3);
        for (int c = 0; c < corners; ++c) {
          const int v = 1 + pick(vertices);
          text += pick(2) ? fmt::format(" {}", v) : fmt::format(" {}", v - vertices - 1);
          if (pick(8) == 0) text += "/1/1";
          if (pick(10) == 0) text += " \\\n";
        }
        text += pick(6) == 0 ? " # c\r\n" : "\n";
      } else if (kind == 6) {
        text += fmt::format("{} part{}\n", pick(2) ? "o" : "g", pick(4));
      } else if (kind == 7) {
        text += pick(2) ? "g\n" : "# comment\n";
      } else if (kind == 8) {
        text += "vt 0.5 0.5\nvn 0 0 1\n";
      } else if (kind == 9) {
        text += fmt::format("f 1 2 {}\n", vertices + 1 + pick(3));  // out of range
      } else if (kind == 10) {
        text += "v 1 2\n";  // too few numbers
      } else {
        text += fmt::format("f -{} 1 2\n", vertices + 1);  // before the first vertex
      }
    }
    if (hostile && pick(2)) text.resize(rng() % (text.size() + 1));  // truncated anywhere
    for (size_t pieces : {2, 3, 5, 8}) require_same_as_serial(text, pieces);
  }
}

TEST_CASE("read_obj: a big file is read in pieces with the serial result", "[io]") {
  // Past the size read on one thread: a grid of quads in named rows, faces by relative indices.
  std::string text;
  const int columns = 300;
  for (int row = 0; text.size() < (size_t{3} << 20); ++row) {
    text += fmt::format("g row{}\n", row % 7);
    for (int c = 0; c < columns; ++c) text += fmt::format("v {} {} 0.125\n", c, row);
    if (row > 0)
      for (int c = 0; c + 1 < columns; ++c)
        text += fmt::format("f {} {} {} {}\n", c - 2 * columns, c + 1 - 2 * columns,
                            c + 1 - columns, c - columns);
  }
  const LoadResult whole = read_obj(text);
  REQUIRE(whole.ok());
  require_same_as_serial(text, 4);
  CHECK(whole.mesh.triangles == read_obj(text, 1).mesh.triangles);
  CHECK(whole.mesh.names.size() == 7);
}

}  // namespace
}  // namespace meshlog
