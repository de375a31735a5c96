#include "io/read_ply.hpp"

#include <catch2/catch.hpp>
#include <limits>

#include "io/model_bytes.hpp"

namespace meshlog {
namespace {

using test::put;

TEST_CASE("read_ply: cube reads the same in all three encodings", "[io]") {
  test::Cube cube = test::box_cube();
  for (std::string encoding : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    INFO(encoding);
    LoadResult r = read_ply(test::cube_ply(encoding));
    REQUIRE(r.ok());
    CHECK(r.mesh.format == "ply");
    CHECK(r.mesh.positions == cube.corners);
    CHECK(r.mesh.triangles == test::fan_triangles(cube));
  }
}

TEST_CASE("read_ply: vertex_index spelling, CRLF header and uchar coordinates", "[io]") {
  // Older writers name the list vertex_index; coordinates may be any integer type.
  std::string bytes =
      "ply\r\nformat binary_little_endian 1.0\r\nelement vertex 3\r\nproperty uchar x\r\n"
      "property char y\r\nproperty ushort z\r\nelement face 1\r\n"
      "property list ushort uint vertex_index\r\nend_header\r\n";
  for (int v = 0; v < 3; ++v) {
    put<uint8_t>(bytes, static_cast<uint8_t>(250 + v));
    put<int8_t>(bytes, static_cast<int8_t>(-v));
    put<uint16_t>(bytes, static_cast<uint16_t>(1000 * v));
  }
  put<uint16_t>(bytes, 3);
  for (uint32_t i : {2u, 1u, 0u}) put<uint32_t>(bytes, i);
  LoadResult r = read_ply(bytes);
  REQUIRE(r.ok());
  CHECK(r.mesh.positions == std::vector<Vec3>{{250, 0, 0}, {251, -1, 1000}, {252, -2, 2000}});
  CHECK(r.mesh.triangles == std::vector<std::array<uint32_t, 3>>{{2, 1, 0}});
}

TEST_CASE("read_ply: header claiming 10^12 vertices fails before allocating", "[io]") {
  // 10^12 float triples would be 24 TB; the bytes present hold a few records at most.
  for (std::string encoding : {"ascii", "binary_little_endian"}) {
    INFO(encoding);
    std::string bytes = "ply\nformat " + encoding +
                        " 1.0\nelement vertex 1000000000000\nproperty float x\n"
                        "property float y\nproperty float z\nend_header\n0 0 0\n";
    LoadResult r = read_ply(bytes);
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error, Catch::StartsWith("ply: line 3:"));
    CHECK_THAT(r.error, Catch::Contains("1000000000000") || Catch::Contains("32-bit"));
  }
  // Faces too: 10^12 records with a one-byte list count each.
  std::string faces =
      "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1000000000000\n"
      "property list uchar int vertex_indices\nend_header\n";
  faces += std::string(64, '\0');
  LoadResult r = read_ply(faces);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error, Catch::Contains("claims 1000000000000 records"));
}

TEST_CASE("read_ply: huge list count in binary fails, not loops", "[io]") {
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list uint int vertex_indices\nend_header\n";
  for (int k = 0; k < 9; ++k) put<float>(bytes, static_cast<float>(k));
  put<uint32_t>(bytes, 0xFFFFFFFFu);
  put<int32_t>(bytes, 0);
  LoadResult r = read_ply(bytes);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error, Catch::Contains("face 0"));
}

TEST_CASE("read_ply: truncated binary body names the byte offset", "[io]") {
  std::string bytes = test::cube_ply("binary_little_endian");
  bytes.resize(bytes.size() - 40);  // cuts into the face records
  LoadResult r = read_ply(bytes);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error, Catch::StartsWith("ply: byte ") && Catch::Contains("truncated"));
}

TEST_CASE("read_ply: face index out of range", "[io]") {
  std::string bytes =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n";
  LoadResult r = read_ply(bytes);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error == "ply: line 13: face 0 index 3 out of range (3 vertices)");
}

TEST_CASE("read_ply: non-finite binary coordinate names its byte offset", "[io]") {
  std::string header =
      "ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  std::string bytes = header;
  for (float v : {0.0f, 0.0f, 0.0f, 1.0f, std::numeric_limits<float>::infinity(), 0.0f}) {
    put<float>(bytes, v, true);
  }
  LoadResult r = read_ply(bytes);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error ==
        fmt::format("ply: byte {}: vertex 1 has a non-finite coordinate", header.size() + 12));
}

TEST_CASE("read_ply: malformed headers are errors naming the line", "[io]") {
  CHECK(read_ply("plx\n").error == "ply: line 1: missing 'ply' magic line");
  LoadResult no_end = read_ply("ply\nformat ascii 1.0\nelement vertex 1\n");
  CHECK_THAT(no_end.error, Catch::Contains("no end_header"));
  LoadResult bad_type = read_ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty flt x\n");
  CHECK(bad_type.error == "ply: line 4: unknown property type 'flt'");
  LoadResult no_xyz =
      read_ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n");
  CHECK_THAT(no_xyz.error, Catch::Contains("lacks scalar x, y and z"));
}

}  // namespace
}  // namespace meshlog
