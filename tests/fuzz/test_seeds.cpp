// The seed corpus of the fuzz targets (written by meshlog-fuzz-seeds): every seed is a good
// input of its target, so the fuzzing starts from the paths a real file takes.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/keyframe_wire.hpp"
#include "cache/note_encoding.hpp"
#include "git/lfs.hpp"
#include "git/parse_date.hpp"
#include "io/load_mesh.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kCorpus = fs::path(MESHLOG_SOURCE_DIR) / "tests" / "fuzz";

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// The seeds of one target, by file name.
std::vector<fs::path> seeds_of(const std::string& target) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kCorpus / target)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("fuzz seeds: every model seed reads, by its file name", "[fuzz]") {
  for (const char* target : {"stl_binary", "stl_ascii", "obj", "ply", "off"}) {
    std::vector<fs::path> files = seeds_of(target);
    CHECK(files.size() >= 2);
    for (const fs::path& file : files) {
      INFO(file.filename().string());
      meshlog::LoadResult r = meshlog::load_mesh(read_bytes(file), file.filename().string());
      INFO(r.error);
      CHECK(r.ok());
    }
  }
}

TEST_CASE("fuzz seeds: the Assimp seeds read, their first byte picking their extension", "[fuzz]") {
  // fuzz-assimp's table: 0 dae, 1 gltf, 2 glb, 3 fbx, 4 3mf (5 none).
  const std::vector<std::string> extensions = {".dae", ".gltf", ".glb", ".fbx", ".3mf"};
  std::vector<fs::path> files = seeds_of("assimp");
  CHECK(files.size() == extensions.size());
  for (const fs::path& file : files) {
    INFO(file.filename().string());
    std::string bytes = read_bytes(file);
    REQUIRE(!bytes.empty());
    REQUIRE(size_t(bytes[0]) < extensions.size());
    CHECK(file.extension() == extensions[size_t(bytes[0])]);
    meshlog::LoadResult r = meshlog::load_mesh(bytes.substr(1), file.filename().string());
    INFO(r.error);
    CHECK(r.ok());
    CHECK(r.mesh.triangles.size() >= 4);
  }
}

TEST_CASE("fuzz seeds: the pointer and date seeds parse", "[fuzz]") {
  for (const fs::path& file : seeds_of("lfs_pointer")) {
    INFO(file.filename().string());
    CHECK(meshlog::parse_lfs_pointer(read_bytes(file)));
  }
  std::vector<fs::path> dates = seeds_of("parse_date");
  CHECK(dates.size() >= 5);
  for (const fs::path& file : dates) {
    std::string text = read_bytes(file);
    INFO(text);
    CHECK(meshlog::parse_date(text, 1704067200));
  }
}

TEST_CASE("fuzz seeds: every keyframe record seed decodes under the target's key", "[fuzz]") {
  std::vector<fs::path> files = seeds_of("keyframe_record");
  CHECK(files.size() >= 2);
  size_t surfaces = 0;
  for (const fs::path& file : files) {
    INFO(file.filename().string());
    std::optional<meshlog::StoredKeyframe> back =
        meshlog::decode_keyframe(read_bytes(file), "fuzz key");
    REQUIRE(back);
    surfaces += back->keyframe.surfaces.size();
  }
  CHECK(surfaces >= 3);  // the cube's, and the two of two_cubes
}

TEST_CASE("fuzz seeds: every note seed decodes, its keyframe entry valid", "[fuzz]") {
  std::vector<fs::path> files = seeds_of("note");
  CHECK(files.size() >= 2);
  for (const fs::path& file : files) {
    INFO(file.filename().string());
    std::optional<meshlog::NoteEntries> entries = meshlog::decode_note(read_bytes(file));
    REQUIRE(entries);
    size_t valid = 0;
    for (const auto& [key, bytes] : *entries) valid += meshlog::valid_entry(key, bytes);
    CHECK(valid == 1);
  }
}
