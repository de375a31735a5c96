#include "io/read_stl.hpp"

#include <catch2/catch.hpp>
#include <limits>

#include "io/load_mesh.hpp"
#include "io/model_bytes.hpp"

namespace meshlog {
namespace {

using test::binary_stl;
using test::box_cube;
using test::cube_facets;

// STL is a soup: facet f's corners must come back as positions 3f, 3f+1, 3f+2.
void require_soup(const Mesh& mesh, const std::vector<std::array<Vec3, 3>>& facets) {
  REQUIRE(mesh.triangles.size() == facets.size());
  REQUIRE(mesh.positions.size() == 3 * facets.size());
  for (size_t f = 0; f < facets.size(); ++f) {
    uint32_t base = static_cast<uint32_t>(3 * f);
    CHECK(mesh.triangles[f] == std::array<uint32_t, 3>{base, base + 1, base + 2});
    for (int k = 0; k < 3; ++k) CHECK(mesh.positions[base + k] == facets[f][k]);
  }
}

TEST_CASE("read_stl: binary cube gives a 36-position soup", "[io]") {
  // The box's coordinates are small integers, exact in float, so positions compare exactly.
  auto facets = cube_facets(box_cube());
  LoadResult r = read_stl(binary_stl(facets));
  REQUIRE(r.ok());
  CHECK(r.mesh.format == "stl");
  require_soup(r.mesh, facets);
  CHECK(r.mesh.names.empty());
  CHECK(r.mesh.triangle_names.empty());
}

TEST_CASE("read_stl: binary file whose header begins with 'solid' is read as binary", "[io]") {
  // Many exporters write "solid <name>" into the binary header; only the size rule may decide.
  auto facets = cube_facets(box_cube());
  LoadResult r = read_stl(binary_stl(facets, "solid cube exported as binary"));
  REQUIRE(r.ok());
  require_soup(r.mesh, facets);
}

TEST_CASE("read_stl: ascii solids name their facets", "[io]") {
  // Two solids in one file are two parts; a repeated solid name is the same part again.
  auto facets = cube_facets(box_cube());
  std::vector<std::array<Vec3, 3>> left(facets.begin(), facets.begin() + 4);
  std::vector<std::array<Vec3, 3>> right(facets.begin() + 4, facets.begin() + 10);
  std::vector<std::array<Vec3, 3>> again(facets.begin() + 10, facets.end());
  std::string text = test::ascii_stl_solid("left", left) + test::ascii_stl_solid("right", right) +
                     test::ascii_stl_solid("left", again);
  LoadResult r = read_stl(text);
  REQUIRE(r.ok());
  require_soup(r.mesh, facets);
  REQUIRE(r.mesh.names == std::vector<std::string>{"left", "right"});
  REQUIRE(r.mesh.triangle_names.size() == 12);
  for (size_t f = 0; f < 12; ++f) CHECK(r.mesh.triangle_names[f] == (f >= 4 && f < 10 ? 1u : 0u));
}

TEST_CASE("read_stl: ascii accepts upper-case keywords, CRLF and a missing endsolid", "[io]") {
  // Some CAD exporters shout; Windows tools write CRLF; truncated-but-complete facets are common.
  std::string text =
      "SOLID part\r\nFACET NORMAL 0 0 1\r\nOUTER LOOP\r\nVERTEX 0 0 0\r\nVERTEX 1 0 0\r\n"
      "VERTEX +0 1e0 0\r\nENDLOOP\r\nENDFACET\r\n";
  LoadResult r = read_stl(text);
  REQUIRE(r.ok());
  REQUIRE(r.mesh.positions.size() == 3);
  CHECK(r.mesh.positions[2] == Vec3(0, 1, 0));
  CHECK(r.mesh.names == std::vector<std::string>{"part"});
}

TEST_CASE("read_stl: a keyword that only starts like the expected one is named, with its line",
          "[io]") {
  const std::string head = "solid s\nfacet normal 0 0 1\nouter loop\n";
  const std::string loop = "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\n";
  CHECK(read_stl("solid s\nfacets normal 0 0 1\n").error ==
        "stl: line 2: expected 'facet' or 'endsolid', found 'facets'");
  CHECK(read_stl(head + "vertex 0 0 0\nvertexx 1 0 0\n").error ==
        "stl: line 5: expected 'vertex' or 'endloop', found 'vertexx'");
  CHECK(read_stl(head + "vert").error ==
        "stl: line 4: expected 'vertex' or 'endloop', found 'vert'");
  CHECK(read_stl("solid s\nfacet normals 0 0 1\n").error ==
        "stl: line 2: expected 'normal' after 'facet'");
  CHECK(read_stl(head + loop + "endfacetendsolid\n").error == "stl: line 8: expected 'endfacet'");
  // The same words in another case are the keywords themselves.
  CHECK(
      read_stl("solid s\nFacet Normal 0 0 1\nOuter Loop\n" + loop + "EndFacet\nendsolid s\n").ok());
}

TEST_CASE("read_stl: one anonymous ascii solid carries no names", "[io]") {
  LoadResult r = read_stl(test::ascii_stl_solid("", cube_facets(box_cube())));
  REQUIRE(r.ok());
  CHECK(r.mesh.names.empty());
  CHECK(r.mesh.triangle_names.empty());
}

TEST_CASE("read_stl: binary count that disagrees with the length is an error", "[io]") {
  auto facets = cube_facets(box_cube());
  LoadResult r = read_stl(binary_stl(facets, "solid liar", 13));
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error, Catch::StartsWith("stl: byte 80:") && Catch::Contains("facet count 13"));
  CHECK(r.mesh.triangles.empty());
}

TEST_CASE("read_stl: truncated binary file is an error that says shorter", "[io]") {
  std::string bytes = binary_stl(cube_facets(box_cube()));
  bytes.resize(bytes.size() - 20);  // cut inside the last facet
  LoadResult r = read_stl(bytes);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error, Catch::Contains("20 bytes shorter"));
  LoadResult tiny = read_stl(std::string("\x01\x02\x03", 3));
  REQUIRE_FALSE(tiny.ok());
  CHECK_THAT(tiny.error, Catch::StartsWith("stl: 3 bytes is shorter"));
}

TEST_CASE("read_stl: bytes after the last facet are ignored with a warning", "[io]") {
  // Issue 11: sloppy exporters append a newline, one byte or a padding block; the facets the
  // count names are all there.
  auto facets = cube_facets(box_cube());
  for (std::string tail : {std::string("\n"), std::string(1, '\0'), std::string(50, ' ')}) {
    INFO(tail.size());
    LoadResult r = read_stl(binary_stl(facets) + tail);
    INFO(r.error);
    REQUIRE(r.ok());
    require_soup(r.mesh, facets);
    CHECK(r.warning == fmt::format("stl: {} after the last of the 12 facets ignored",
                                   tail.size() == 1 ? "1 byte" : "50 bytes"));
  }
}

TEST_CASE("read_stl: a facet count of 0 before whole facets is read from the length", "[io]") {
  auto facets = cube_facets(box_cube());
  LoadResult r = read_stl(binary_stl(facets, "streamed", 0));
  INFO(r.error);
  REQUIRE(r.ok());
  require_soup(r.mesh, facets);
  CHECK(r.warning == "stl: the facet count is 0; read 12 facets from the length");
}

TEST_CASE("read_stl: non-finite binary coordinate names its byte offset", "[io]") {
  auto facets = cube_facets(box_cube());
  facets[1][2].y() = std::numeric_limits<double>::quiet_NaN();
  LoadResult r = read_stl(binary_stl(facets));
  REQUIRE_FALSE(r.ok());
  // Facet 1 starts at 84 + 50; its third vertex at +12 (normal) +24.
  CHECK_THAT(r.error, Catch::StartsWith("stl: byte 170:") && Catch::Contains("non-finite"));
}

TEST_CASE("read_stl: non-finite ascii coordinate names its line", "[io]") {
  std::string text =
      "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex inf 0 0\nvertex 0 1 0\n"
      "endloop\nendfacet\nendsolid s\n";
  LoadResult r = read_stl(text);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error == "stl: line 5: non-finite vertex coordinate");
}

TEST_CASE("read_stl: misspelt ascii keyword names its line", "[io]") {
  std::string text = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertx 1 0 0\n";
  LoadResult r = read_stl(text);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error, Catch::StartsWith("stl: line 5:") && Catch::Contains("'vertx'"));
}

}  // namespace
}  // namespace meshlog
