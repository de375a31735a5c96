// meshlog-fuzz-seeds: writes the seed corpus of the fuzz targets, tests/fuzz/<target>/, and
// their dictionaries, tests/fuzz/<target>.dict, all from code (no file of anyone else's):
//
//   meshlog-fuzz-seeds <dir>     (the repository's corpus: meshlog-fuzz-seeds tests/fuzz)
//
// The seeds are small valid files that reach the paths each reader has (binary STL with a
// "solid" header, padding, a zero count; several ASCII solids; every OBJ corner form; all three
// PLY encodings; COFF; each Assimp format fuzz-assimp picks with its first byte). libFuzzer
// grows the corpus from them; tests/fuzz/test_seeds.cpp checks that every seed still reads.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "analysis/keyframe_wire.hpp"
#include "analysis/make_keyframe.hpp"
#include "assimp_seeds.hpp"
#include "cache/keyframe_cache.hpp"
#include "cache/note_encoding.hpp"
#include "io/load_mesh.hpp"
#include "io/model_bytes.hpp"

namespace fs = std::filesystem;
using namespace meshlog;

namespace {

struct Seed {
  std::string target, name, bytes;
};

std::vector<Seed> seeds() {
  const test::Cube cube = test::box_cube();
  const auto facets = test::cube_facets(cube);
  const std::vector<std::array<Vec3, 3>> one = {facets[0]};
  std::vector<Seed> s;
  // Binary STL: fuzz-stl_binary fixes the count up when the first byte is even ('b'), and
  // keeps it for an odd one ('s' of "solid"), so both halves of the target have a seed.
  s.push_back({"stl_binary", "cube.stl", test::binary_stl(facets)});
  s.push_back({"stl_binary", "solid_header.stl", test::binary_stl(facets, "solid but binary")});
  s.push_back({"stl_binary", "padded.stl", test::binary_stl(one) + "\n\n"});
  s.push_back({"stl_binary", "count_zero.stl", test::binary_stl(one, "binary", 0)});
  s.push_back({"stl_ascii", "cube.stl", test::ascii_stl_solid("box", facets)});
  s.push_back({"stl_ascii", "two_solids.stl",
               test::ascii_stl_solid("left", one) + test::ascii_stl_solid("right", one)});
  s.push_back({"stl_ascii", "upper_crlf.stl",
               "SOLID\r\nFACET NORMAL 0 0 1\r\nOUTER LOOP\r\nVERTEX 0 0 0\r\nVERTEX 1 0 0\r\n"
               "VERTEX 0 1 0\r\nENDLOOP\r\nENDFACET\r\n"});
  s.push_back({"obj", "cube.obj", test::cube_obj(cube)});
  s.push_back({"obj", "corners_names.obj",
               "mtllib a.mtl\nv 0 0 0\nv 1 0 \\\n 0\nv 0 1 0 1\nvt 0 0\nvn 0 0 1\n"
               "o wheel\nf 1 2 3\ng body panel\nf -3/1 -2/1 -1/1\nf 1//1 2//1 3//1\n"
               "usemtl red\ns off\nl 1 2\nf 1/1/1 2/1/1 3/1/1 1\n"});
  for (const char* encoding : {"ascii", "binary_little_endian", "binary_big_endian"})
    s.push_back({"ply", fmt::format("cube_{}.ply", encoding), test::cube_ply(encoding)});
  s.push_back({"off", "cube.off", test::cube_off(cube)});
  s.push_back({"off", "coff.off",
               "COFF 4 2 0 # a square\n0 0 0 255 0 0 255\n1 0 0 255 0 0 255\n"
               "1 1 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2 0.5 0.5 0.5\n\n3 0 2 3\n"});
  // fuzz-assimp: the first byte picks the extension (0 dae, 1 gltf, 2 glb, 3 fbx, 4 3mf).
  s.push_back({"assimp", "collada.dae", '\0' + fixtures::collada_seed()});
  s.push_back({"assimp", "gltf.gltf", '\1' + fixtures::gltf_seed()});
  s.push_back({"assimp", "glb.glb", '\2' + fixtures::glb_seed()});
  s.push_back({"assimp", "fbx.fbx", '\3' + fixtures::fbx_seed()});
  s.push_back({"assimp", "3mf.3mf", '\4' + fixtures::threemf_zip(fixtures::threemf_model())});
  const std::string oid(64, 'a');
  s.push_back({"lfs_pointer", "pointer",
               "version https://git-lfs.github.com/spec/v1\noid sha256:" + oid + "\nsize 12345\n"});
  s.push_back({"lfs_pointer", "extensions_crlf",
               "version https://git-lfs.github.com/spec/v1\r\next-0-foo sha256:" + oid +
                   "\r\noid sha256:" + oid + "\r\nsize 0\r\n"});
  // fuzz-keyframe_record: records as the cache writes them, under the target's key.
  {
    constexpr std::string_view kKey = "fuzz key";
    auto record = [&](std::string_view key, const std::string& obj, const char* warning) {
      const LoadResult loaded = load_mesh(obj, "model.obj");
      return encode_keyframe(key, {make_keyframe(loaded.mesh), "obj", warning});
    };
    // Two parts: the cube and a copy 3 along x (OBJ indices count over the whole file).
    std::string two = "o a\n" + test::cube_obj(cube) + "o b\n";
    for (const Vec3& v : cube.corners) two += fmt::format("v {} {} {}\n", v.x() + 3, v.y(), v.z());
    const uint32_t base = uint32_t(cube.corners.size()) + 1;
    for (const auto& q : cube.quads)
      two += fmt::format("f {} {} {} {}\n", q[0] + base, q[1] + base, q[2] + base, q[3] + base);
    s.push_back({"keyframe_record", "cube.mlk", record(kKey, test::cube_obj(cube), "")});
    s.push_back({"keyframe_record", "two_cubes.mlk", record(kKey, two, "a warning")});
    s.push_back({"keyframe_record", "empty.mlk",
                 encode_keyframe(kKey, {make_keyframe(Mesh{}), "none", ""})});
    // fuzz-note: the note --export writes for a version (its keyframe under its cache key), and
    // one with an entry that valid_entry refuses.
    // A key of the cache's form with a fixed engine, so that the seeds do not change with it.
    const std::string key = "blob " + std::string(40, 'a') + "\nreader obj\nengine fuzz\n";
    const std::string entry = record(key, test::cube_obj(cube), "");
    s.push_back({"note", "keyframe.note", encode_note({{key, entry}})});
    s.push_back({"note", "refused_entry.note",
                 encode_note({{key, entry}, {KeyframeCache::comparisons_key(key), "MLC1"}})});
  }
  int n = 0;
  for (const char* date : {"1704067200", "@1704067200", "2024-01-02", "2024-01-02 10:20",
                           "2024-01-02T10:20:30.5Z", "2024-01-02 10:20:30 +02:00",
                           "2024-01-02 -0500", "now", "yesterday", "3 weeks ago", "1 year ago"})
    s.push_back({"parse_date", fmt::format("date_{:02}", n++), date});
  return s;
}

// libFuzzer dictionaries: the words a mutation is unlikely to spell by chance.
std::vector<std::pair<std::string, std::vector<std::string>>> dictionaries() {
  return {
      {"stl_ascii",
       {"solid", "endsolid", "facet", "normal", "outer", "loop", "vertex", "endloop", "endfacet",
        "nan", "inf", "1e308"}},
      {"obj",
       {"v ", "vt ", "vn ", "vp ", "f ", "o ", "g ", "l ", "s ", "usemtl", "mtllib", "//", "\\\n",
        "-1", "nan", "1e308"}},
      {"ply",
       {"ply\n",
        "format ascii 1.0\n",
        "format binary_little_endian 1.0\n",
        "format binary_big_endian 1.0\n",
        "element",
        "property",
        "list",
        "vertex",
        "face",
        "vertex_indices",
        "vertex_index",
        "end_header\n",
        "uchar",
        "int",
        "uint",
        "float",
        "double",
        "int64",
        "uint64",
        "char",
        "short",
        "ushort",
        "float32",
        "float64",
        "int8"}},
      {"off", {"OFF", "COFF", "NOFF", "CNOFF", "STOFF", "4OFF", "BINARY", "nan", "4294967295"}},
      {"lfs_pointer",
       {"version https://git-lfs.github.com/spec/v1", "oid sha256:", "size ", "ext-0-", "\r\n",
        "18446744073709551616"}},
      {"parse_date", {"now",    "yesterday", " ago", "second", "minute",    "hour",      "day",
                      "week",   "month",     "year", "s ago",  "Z",         "UTC",       "GMT",
                      "+14:00", "-0500",     "T",    "@",      "999999999", "9999-12-31"}},
  };
}

// A dictionary entry: printable ASCII as is, quote, backslash and everything else as \xNN.
std::string dict_entry(const std::string& word) {
  std::string out = "\"";
  for (unsigned char c : word) {
    if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\')
      out += char(c);
    else
      out += fmt::format("\\x{:02X}", c);
  }
  return out + "\"";
}

void write_file(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: meshlog-fuzz-seeds <dir>\n");
    return 2;
  }
  const fs::path dir = argv[1];
  for (const Seed& seed : seeds()) write_file(dir / seed.target / seed.name, seed.bytes);
  for (const auto& [target, words] : dictionaries()) {
    std::string text =
        fmt::format("# libFuzzer dictionary of fuzz-{} (meshlog-fuzz-seeds)\n", target);
    for (const std::string& w : words) text += dict_entry(w) + "\n";
    write_file(dir / (target + ".dict"), text);
  }
  return 0;
}
