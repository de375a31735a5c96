#include <catch2/catch.hpp>

#include "io/load_mesh.hpp"
#include "io/mesh_wire.hpp"
#include "io/model_bytes.hpp"
#include "io/read_assimp_guarded.hpp"

namespace meshlog {
namespace {

// Small limits so that the runaway reproducers hit them in a second or two, not in a minute.
ReadLimits test_limits() {
  ReadLimits limits;
  limits.importer_memory = uint64_t{256} << 20;
  limits.importer_cpu_seconds = 10;
  limits.importer_wall_seconds = 30;
  return limits;
}

TEST_CASE("read_assimp_guarded: a valid COLLADA file comes back whole from the child", "[io]") {
  LoadResult r = read_assimp_guarded(test::triangle_collada(), "dae", {}, test_limits());
  INFO(r.error);
  REQUIRE(r.ok());
  CHECK(r.mesh.format == "dae");
  REQUIRE(r.mesh.triangles.size() == 1);
  REQUIRE(r.mesh.positions.size() == 3);
  REQUIRE(r.mesh.names.size() == 1);
  CHECK(r.mesh.names[0] == "tri");
}

TEST_CASE("read_assimp_guarded: count=\"e\" in a float_array crashes the importer, not us",
          "[io]") {
  // Issue 11: Assimp 5.2 dereferences null on a non-numeric count and the whole run died of
  // SIGSEGV.
  LoadResult r = read_assimp_guarded(test::triangle_collada("e"), "dae", {}, test_limits());
  INFO(r.error);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error.starts_with("dae: the COLLADA importer "));
  CHECK(r.mesh.triangles.empty());
}

TEST_CASE("read_assimp_guarded: a control byte in <p> runs into the memory limit", "[io]") {
  // Issue 11: one control byte inside the index list made memory grow ~170 MB/s to ~10 GB.
  LoadResult r =
      read_assimp_guarded(test::triangle_collada("9", "0 1\x01 2"), "dae", {}, test_limits());
  INFO(r.error);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error == "dae: the COLLADA importer needed more than 256 MiB on this file");
}

TEST_CASE("read_assimp_guarded: a GLB JSON chunk claiming 0x80000000 bytes stays in bounds",
          "[io]") {
  // Issue 11: a 456-byte file cost 16.7 s and 2.1 GB before "No suitable reader found".
  std::string json = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": []}], "scene": 0})";
  LoadResult r = read_assimp_guarded(test::glb(json, 0x80000000u), "glb", {}, test_limits());
  INFO(r.error);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error.starts_with("glb: "));
}

TEST_CASE("read_assimp_guarded: the CPU limit ends an importer that does not finish", "[io]") {
  // The same runaway <p> with room in memory but one second of CPU time.
  ReadLimits limits = test_limits();
  limits.importer_memory = uint64_t{64} << 30;
  limits.importer_cpu_seconds = 1;
  LoadResult r = read_assimp_guarded(test::triangle_collada("9", "0 1\x01 2"), "dae", {}, limits);
  INFO(r.error);
  REQUIRE_FALSE(r.ok());
  bool limit_named = r.error ==
                         "dae: the COLLADA importer needed more than 1 s of CPU time on "
                         "this file" ||
                     r.error.find("needed more than 64 GiB") != std::string::npos;
  CHECK(limit_named);
}

TEST_CASE("load_mesh: a crashing importer costs one frame's result, with the reason", "[io]") {
  LoadResult r = load_mesh(test::triangle_collada("e"), "model.dae");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error.find("COLLADA importer") != std::string::npos);
  CHECK(r.mesh.format == "dae");
}

TEST_CASE("importer_name: the names users know", "[io]") {
  CHECK(importer_name("dae") == "COLLADA");
  CHECK(importer_name("GLB") == "glTF");
  CHECK(importer_name("fbx") == "FBX");
  CHECK(importer_name("") == "Assimp");
}

TEST_CASE("decode_load_result: round trip, and every malformed record refused", "[io]") {
  LoadResult in;
  in.mesh.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  in.mesh.triangles = {{0, 1, 2}};
  in.mesh.triangle_names = {0};
  in.mesh.names = {"tri \x1b name"};
  in.mesh.format = "dae";
  std::string bytes = encode_load_result(in);
  auto out = decode_load_result(bytes);
  REQUIRE(out);
  CHECK(out->mesh.positions == in.mesh.positions);
  CHECK(out->mesh.triangles == in.mesh.triangles);
  CHECK(out->mesh.triangle_names == in.mesh.triangle_names);
  CHECK(out->mesh.names == in.mesh.names);
  CHECK(out->mesh.format == "dae");

  SECTION("every truncation is refused") {
    for (size_t n = 0; n < bytes.size(); ++n) CHECK_FALSE(decode_load_result(bytes.substr(0, n)));
  }
  SECTION("trailing bytes are refused") {
    CHECK_FALSE(decode_load_result(bytes + "x"));
  }
  SECTION("an index past the positions is refused") {
    LoadResult bad = in;
    bad.mesh.triangles = {{0, 1, 3}};
    CHECK_FALSE(decode_load_result(encode_load_result(bad)));
  }
  SECTION("a count larger than the bytes is refused before allocating") {
    std::string huge = bytes;
    huge[4 + 7] = '\x7f';  // the high byte of the position count
    CHECK_FALSE(decode_load_result(huge));
  }
}

}  // namespace
}  // namespace meshlog
