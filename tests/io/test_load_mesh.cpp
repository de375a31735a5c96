#include "io/load_mesh.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "io/model_bytes.hpp"

namespace meshlog {
namespace {

TEST_CASE("load_mesh: the extension picks the native reader", "[io]") {
  test::Cube cube = test::box_cube();
  CHECK(load_mesh(test::cube_obj(cube), "models/box.OBJ").mesh.format == "obj");
  CHECK(load_mesh(test::cube_off(cube), "box.off").mesh.format == "off");
  LoadResult stl = load_mesh(test::binary_stl(test::cube_facets(cube)), "box.stl");
  REQUIRE(stl.ok());
  CHECK(stl.mesh.triangles.size() == 12);
}

TEST_CASE("load_mesh: content is sniffed when the extension says nothing", "[io]") {
  // Blobs may come without a usable name (a renamed file, a git object on its own).
  test::Cube cube = test::box_cube();
  struct Case {
    std::string bytes, name, format;
  };
  std::vector<Case> cases = {
      {test::cube_obj(cube), "box", "obj"},
      {test::cube_off(cube), "box.model", "off"},
      {test::binary_stl(test::cube_facets(cube), "solid but binary"), "noext", "stl"},
      {test::ascii_stl_solid("box", test::cube_facets(cube)), "box.txt", "stl"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
       "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "", "ply"},
  };
  for (const Case& c : cases) {
    INFO(c.format << " named '" << c.name << "'");
    LoadResult r = load_mesh(c.bytes, c.name);
    REQUIRE(r.ok());
    CHECK(r.mesh.format == c.format);
    CHECK_FALSE(r.mesh.triangles.empty());
  }
}

TEST_CASE("load_mesh: empty input is an error for every format", "[io]") {
  for (std::string name : {"a.stl", "a.obj", "a.ply", "a.off", "a.gltf", "noext"}) {
    LoadResult r = load_mesh("", name);
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error, Catch::EndsWith(": empty file"));
  }
}

TEST_CASE("load_mesh: a git-lfs pointer is recognised, not parsed", "[io]") {
  // An OBJ reader would skip every line of a pointer and report no triangles; say what it is.
  std::string pointer =
      "version https://git-lfs.github.com/spec/v1\n"
      "oid sha256:4d7a214614ab2935c943f9e0ff69d22eadbb8f32b1258daaa5e2ca24d17e2393\n"
      "size 12345\n";
  for (std::string name : {"a.obj", "a.stl", "a.gltf", "noext"}) {
    LoadResult r = load_mesh(pointer, name);
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error, Catch::Contains("git-lfs pointer, not the model: run `git lfs pull`"));
  }
}

TEST_CASE("load_mesh: a file with zero triangles is an error", "[io]") {
  CHECK(load_mesh("v 0 0 0\nv 1 0 0\n", "a.obj").error == "obj: no triangles");
  CHECK(load_mesh(test::binary_stl({}), "a.stl").error == "stl: no triangles");
  CHECK(load_mesh("OFF\n1 0 0\n0 0 0\n", "a.off").error == "off: no triangles");
}

TEST_CASE("load_mesh: garbage bytes give a one-line error, never a crash", "[io]") {
  // Fixed seed: the same garbage every run. Names cover each native reader, Assimp with a hint,
  // and Assimp sniffing on its own.
  std::mt19937 rng(12345);
  for (size_t size : {1, 83, 84, 500, 4096}) {
    std::string bytes(size, '\0');
    for (char& c : bytes) c = static_cast<char>(rng());
    for (std::string name : {"g.stl", "g.obj", "g.ply", "g.off", "g.gltf", "g.fbx", "g"}) {
      INFO(name << " " << size);
      LoadResult r = load_mesh(bytes, name);
      REQUIRE_FALSE(r.ok());
      CHECK(r.error.find('\n') == std::string::npos);
      CHECK(r.mesh.triangles.empty());
    }
  }
}

TEST_CASE("load_mesh: gigantic counts fail without allocating", "[io]") {
  // A binary STL header claiming 2^32-1 facets in 134 bytes.
  std::string stl = test::binary_stl(test::cube_facets(test::box_cube()), "x", 0xFFFFFFFF);
  stl.resize(134);
  CHECK_THAT(load_mesh(stl, "a.stl").error, Catch::Contains("facet count 4294967295"));
  LoadResult ply = load_mesh(
      "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 999999999999\nproperty list uchar int vertex_indices\n"
      "end_header\n" +
          std::string(36, '\0'),
      "a.ply");
  CHECK_THAT(ply.error, Catch::StartsWith("ply: line 7:") && Catch::Contains("999999999999"));
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_CASE("load_mesh: the real furniture models have their documented triangle counts", "[io]") {
  // Counts from ../shared/data/models/SOURCES.md; the quads and n-gons in these files make
  // them a check of fan triangulation at scale.
  std::filesystem::path dir = std::filesystem::path(MESHLOG_SHARED_DIR) / "data" / "models";
  if (!std::filesystem::is_directory(dir)) {
    WARN("skipped: " << dir << " is absent");
    return;
  }
  struct Model {
    const char* file;
    size_t triangles;
  };
  for (Model m :
       {Model{"fence.obj", 19368}, Model{"childHut.obj", 5468}, Model{"sofa.obj", 17324}}) {
    INFO(m.file);
    std::string bytes = read_file(dir / m.file);
    REQUIRE_FALSE(bytes.empty());
    LoadResult r = load_mesh(bytes, m.file);
    REQUIRE(r.ok());
    CHECK(r.mesh.triangles.size() == m.triangles);
    CHECK_FALSE(r.mesh.names.empty());
    CHECK(r.mesh.triangle_names.size() == m.triangles);
  }
}

}  // namespace
}  // namespace meshlog
