#include "io/read_assimp.hpp"

#include <catch2/catch.hpp>
#include <map>

#include "io/load_mesh.hpp"
#include "io/model_bytes.hpp"
#include "io/read_off.hpp"

namespace meshlog {
namespace {

using test::instanced_gltf;
using test::triangle_buffer;


// What root * child does to the triangle: p -> 2 * (p + (dx, 0, 0)) + (0, 0, 100).
std::vector<Vec3> placed_triangle(double dx) {
  std::vector<Vec3> out;
  for (Vec3 p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}) {
    out.push_back(2 * (p + Vec3(dx, 0, 0)) + Vec3(0, 0, 100));
  }
  return out;
}

// Checks the two instances, in whichever order the importer lists the children.
void require_two_instances(const Mesh& mesh) {
  REQUIRE(mesh.positions.size() == 6);
  REQUIRE(mesh.triangles.size() == 2);
  REQUIRE(mesh.triangle_names.size() == 2);
  std::map<std::string, std::vector<Vec3>> by_name;
  for (size_t t = 0; t < 2; ++t) {
    auto& corners = by_name[mesh.names.at(mesh.triangle_names[t])];
    for (uint32_t i : mesh.triangles[t]) corners.push_back(mesh.positions.at(i));
  }
  REQUIRE(by_name.count("left") == 1);
  REQUIRE(by_name.count("right") == 1);
  for (auto [name, dx] : {std::pair<std::string, double>{"left", -10}, {"right", 10}}) {
    INFO(name);
    std::vector<Vec3> want = placed_triangle(dx);
    REQUIRE(by_name[name].size() == 3);
    for (int k = 0; k < 3; ++k) CHECK((by_name[name][k] - want[k]).norm() < 1e-9);
  }
}

TEST_CASE("read_assimp: glTF with an embedded buffer places each instance by its node", "[io]") {
  std::string gltf =
      instanced_gltf("data:application/octet-stream;base64," + test::base64(triangle_buffer()));
  LoadResult r = load_mesh(gltf, "scene.gltf");
  INFO(r.error);
  REQUIRE(r.ok());
  CHECK(r.mesh.format == "gltf");
  require_two_instances(r.mesh);
}

TEST_CASE("read_assimp: glTF with an external .bin reads it through read_sibling", "[io]") {
  std::vector<std::string> asked;
  SiblingReader siblings = [&](std::string_view path) -> std::optional<std::string> {
    asked.emplace_back(path);
    if (path == "buffers/tri.bin") return triangle_buffer();
    return std::nullopt;
  };
  LoadResult r = load_mesh(instanced_gltf("buffers/tri.bin"), "dir/scene.gltf", siblings);
  INFO(r.error);
  REQUIRE(r.ok());
  require_two_instances(r.mesh);
  CHECK(std::find(asked.begin(), asked.end(), "buffers/tri.bin") != asked.end());

  // Without the sibling the load fails with a message, not a crash.
  LoadResult missing = load_mesh(instanced_gltf("buffers/tri.bin"), "scene.gltf");
  REQUIRE_FALSE(missing.ok());
  CHECK_THAT(missing.error, Catch::StartsWith("gltf: "));
}

TEST_CASE("read_assimp: sibling paths escaping the model's directory are refused", "[io]") {
  // A model must not make the loader read outside its tree: read_sibling only ever sees
  // relative paths without "..". (Assimp's glTF importer retries a missing buffer by its bare
  // file name, so "../secret.bin" may legitimately be asked for as "secret.bin", inside the
  // tree; this sibling reader refuses everything so each variant is tried.)
  for (std::string uri : {"../secret.bin", "a/../../secret.bin", "/etc/passwd",
                          "file:///etc/passwd", "..\\\\secret.bin", "C:/secret.bin"}) {
    INFO(uri);
    std::vector<std::string> asked;
    SiblingReader siblings = [&](std::string_view path) -> std::optional<std::string> {
      asked.emplace_back(path);
      return std::nullopt;
    };
    LoadResult r = load_mesh(instanced_gltf(uri), "scene.gltf", siblings);
    CHECK_FALSE(r.ok());
    for (const std::string& path : asked) {
      INFO(path);
      CHECK(path.find("..") == std::string::npos);
      CHECK(path.find(':') == std::string::npos);
      CHECK(path.find('\\') == std::string::npos);
      CHECK(path.front() != '/');
    }
  }
}

TEST_CASE("read_assimp: OFF through Assimp matches the native reader", "[io]") {
  // A cross-check of the two paths on the same bytes: Assimp triangulates the quads itself, so
  // compare what is invariant: vertex count, triangle count and the set of corner positions.
  test::Cube cube = test::box_cube();
  std::string off = test::cube_off(cube);
  LoadResult native = read_off(off);
  LoadResult assimp = read_assimp(off, "off");
  INFO(assimp.error);
  REQUIRE(native.ok());
  REQUIRE(assimp.ok());
  CHECK(assimp.mesh.format == "off");
  CHECK(assimp.mesh.triangles.size() == native.mesh.triangles.size());
  for (const auto& t : assimp.mesh.triangles) {
    for (uint32_t i : t) {
      const Vec3& p = assimp.mesh.positions.at(i);
      CHECK(std::find(cube.corners.begin(), cube.corners.end(), p) != cube.corners.end());
    }
  }
}

TEST_CASE("read_assimp: a hand-written DirectX .x mesh under a frame transform", "[io]") {
  // The text .x format: a frame translating by (5, 0, 0) that holds one triangle. The frame
  // matrix is row-major with the translation in the last row, as DirectX writes it.
  std::string x =
      "xof 0303txt 0032\n"
      "Frame body {\n"
      "  FrameTransformMatrix {\n"
      "    1.000000,0.000000,0.000000,0.000000,\n"
      "    0.000000,1.000000,0.000000,0.000000,\n"
      "    0.000000,0.000000,1.000000,0.000000,\n"
      "    5.000000,0.000000,0.000000,1.000000;;\n"
      "  }\n"
      "  Mesh tri {\n"
      "    3;\n    0.0;0.0;0.0;,\n    1.0;0.0;0.0;,\n    0.0;1.0;0.0;;\n"
      "    1;\n    3;0,1,2;;\n"
      "  }\n"
      "}\n";
  LoadResult r = load_mesh(x, "tri.x");
  INFO(r.error);
  REQUIRE(r.ok());
  REQUIRE(r.mesh.triangles.size() == 1);
  CHECK(r.mesh.names == std::vector<std::string>{"body"});  // the frame (node) names the part
  std::vector<Vec3> got;
  for (uint32_t i : r.mesh.triangles[0]) got.push_back(r.mesh.positions.at(i));
  // Assimp's .x importer flips winding and handedness settings vary; positions are what matter.
  for (Vec3 want : {Vec3(5, 0, 0), Vec3(6, 0, 0), Vec3(5, 1, 0)}) {
    bool found = false;
    for (const Vec3& p : got) found = found || (p - want).norm() < 1e-6;
    CHECK(found);
  }
}

TEST_CASE("read_assimp: unreadable input gives a one-line error", "[io]") {
  LoadResult r = read_assimp("{ \"asset\": { \"version\": \"2.0\" }, \"nodes\": [", "gltf");
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error, Catch::StartsWith("gltf: "));
  CHECK(r.error.find('\n') == std::string::npos);
  CHECK_FALSE(read_assimp("", "fbx").ok());
  CHECK(assimp_knows_extension("GLTF"));
  CHECK_FALSE(assimp_knows_extension("notaformat"));
}

}  // namespace
}  // namespace meshlog

namespace meshlog {

TEST_CASE("read_assimp: errors do not show Assimp's in-memory file name", "[io]") {
  // ReadFileFromMemory calls the buffer "$$$___magic___$$$.glb"; the user never saw that name.
  LoadResult r = load_mesh(std::string(4000, '\x5a'), "model.glb");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error.starts_with("glb: "));
  CHECK(r.error.find("$$$") == std::string::npos);
}

}  // namespace meshlog
