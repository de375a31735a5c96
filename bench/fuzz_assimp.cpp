// bench-fuzz_assimp: a mutation run of the Assimp path through the guard, against the real binary.
// Not a test: thousands of child processes take minutes.
//
//   bench-fuzz_assimp [--mutants N] [--seed S] [--jobs J] [--keep DIR] [--binary PATH]
//
// For each seed — COLLADA, glTF (buffer inline as a data URI), GLB, ASCII FBX and 3MF (a stored
// zip of the OPC parts) — N mutants (default 800) are written to a temporary folder and read with
// `git-meshlog summary <file>`, J at a time (default 2). Mutations, chosen at random per mutant:
// flipped bits, bytes set to "interesting" values (0, 0xff, quotes, '<', control bytes), spans
// deleted or repeated, a number token replaced by one that broke Assimp before ("e", "-1",
// "4294967296", "1e308", ...), a 32-bit word set to a huge length (GLB chunk headers), the file cut
// short; for 3MF the model XML is mutated and zipped again (valid CRCs) as often as the raw zip.
//
// Prints per format: mutants, read ok, unreadable (the guard's status or the reader's error; of
// those, "caught": the importer crashed in the guarded child, "limit": it ran out of memory or
// time there), other exits, crashes of git-meshlog itself (a signal), runs past the time limit, and
// the slowest run with the largest peak resident memory that wait4 reports for the run (git-meshlog
// and the guarded child it waited for; the child's address space is bounded by the guard, 2 GiB).
// The exit status is 1 when anything crashed or ran over; with
// --keep, those mutants are copied to DIR (then a test input each).
//
// Choices: the real binary, not load_mesh in this process, so that a crash of the parent is seen
// as what a user would see; summary, because it reads one file and exits 0 for a bad one.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "util/run_child.hpp"

namespace fs = std::filesystem;

namespace {

// ---- seeds ----------------------------------------------------------------------------------

std::string collada_seed() {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="mesh0" name="mesh0">
      <mesh>
        <source id="mesh0-pos">
          <float_array id="mesh0-pos-array" count="12">0 0 0 1 0 0 0 1 0 0 0 1</float_array>
          <technique_common>
            <accessor source="#mesh0-pos-array" count="4" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="mesh0-vtx"><input semantic="POSITION" source="#mesh0-pos"/></vertices>
        <triangles count="4"><input semantic="VERTEX" source="#mesh0-vtx" offset="0"/><p>0 1 2 0 1 3 0 2 3 1 2 3</p></triangles>
        <polylist count="1"><input semantic="VERTEX" source="#mesh0-vtx" offset="0"/><vcount>4</vcount><p>0 1 2 3</p></polylist>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="tet" name="tet"><matrix>1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1</matrix><instance_geometry url="#mesh0"/>
        <node id="copy" name="copy"><translate>2 0 0</translate><instance_geometry url="#mesh0"/></node>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

template <typename T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// A tetrahedron as float positions, then uint16 indices: 48 + 24 bytes.
std::string tetra_buffer() {
  std::string bin;
  for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f}) put<float>(bin, v);
  for (uint16_t i : {0, 1, 2, 0, 1, 3, 0, 2, 3, 1, 2, 3}) put<uint16_t>(bin, i);
  return bin;
}

std::string base64(std::string_view bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t n = uint32_t(uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) n |= uint32_t(uint8_t(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) n |= uint8_t(bytes[i + 2]);
    out += alphabet[n >> 18 & 63];
    out += alphabet[n >> 12 & 63];
    out += i + 1 < bytes.size() ? alphabet[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[n & 63] : '=';
  }
  return out;
}

std::string gltf_json(const std::string& buffer) {
  return fmt::format(R"({{
  "asset": {{"version": "2.0"}},
  "scene": 0,
  "scenes": [{{"nodes": [0]}}],
  "nodes": [
    {{"name": "root", "translation": [0, 0, 100], "scale": [2, 2, 2], "children": [1, 2]}},
    {{"name": "left", "mesh": 0, "translation": [-10, 0, 0]}},
    {{"name": "right", "mesh": 0, "rotation": [0, 0, 0.7071068, 0.7071068]}}
  ],
  "meshes": [{{"name": "tet", "primitives": [{{"attributes": {{"POSITION": 0}}, "indices": 1}}]}}],
  "buffers": [{{"byteLength": 72{}}}],
  "bufferViews": [
    {{"buffer": 0, "byteOffset": 0, "byteLength": 48}},
    {{"buffer": 0, "byteOffset": 48, "byteLength": 24}}
  ],
  "accessors": [
    {{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
      "min": [0, 0, 0], "max": [1, 1, 1]}},
    {{"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}}
  ]
}})",
                     buffer);
}

std::string gltf_seed() {
  return gltf_json(
      fmt::format(R"(, "uri": "data:application/octet-stream;base64,{}")", base64(tetra_buffer())));
}

// GLB: header, a JSON chunk, a BIN chunk (both padded to 4 bytes).
std::string glb_seed() {
  std::string json = gltf_json("");
  while (json.size() % 4) json += ' ';
  std::string bin = tetra_buffer();
  std::string out = "glTF";
  put<uint32_t>(out, 2);
  put<uint32_t>(out, uint32_t(12 + 8 + json.size() + 8 + bin.size()));
  put<uint32_t>(out, uint32_t(json.size()));
  put<uint32_t>(out, 0x4E4F534A);  // "JSON"
  out += json;
  put<uint32_t>(out, uint32_t(bin.size()));
  put<uint32_t>(out, 0x004E4942);  // "BIN\0"
  return out + bin;
}

std::string fbx_seed() {
  return R"(; FBX 7.4.0 project file
FBXHeaderExtension:  {
	FBXHeaderVersion: 1003
	FBXVersion: 7400
}
GlobalSettings:  {
	Version: 1000
	Properties70:  {
		P: "UnitScaleFactor", "double", "Number", "",1
	}
}
Objects:  {
	Geometry: 100, "Geometry::tet", "Mesh" {
		Vertices: *12 {
			a: 0,0,0,1,0,0,0,1,0,0,0,1
		}
		PolygonVertexIndex: *12 {
			a: 0,1,-3,0,1,-4,0,2,-4,1,2,-4
		}
	}
	Model: 200, "Model::tet", "Mesh" {
		Version: 232
		Properties70:  {
			P: "Lcl Translation", "Lcl Translation", "", "A",1,2,3
		}
	}
}
Connections:  {
	C: "OO",100,200
	C: "OO",200,0
}
)";
}

std::string threemf_model() {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<model unit="millimeter" xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02">
 <resources>
  <object id="1" type="model" name="tet">
   <mesh>
    <vertices><vertex x="0" y="0" z="0"/><vertex x="1" y="0" z="0"/><vertex x="0" y="1" z="0"/><vertex x="0" y="0" z="1"/></vertices>
    <triangles><triangle v1="0" v2="1" v3="2"/><triangle v1="0" v2="1" v3="3"/><triangle v1="0" v2="2" v3="3"/><triangle v1="1" v2="2" v3="3"/></triangles>
   </mesh>
  </object>
 </resources>
 <build><item objectid="1" transform="1 0 0 0 1 0 0 0 1 5 0 0"/></build>
</model>
)";
}

uint32_t crc32(std::string_view data) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  uint32_t c = 0xFFFFFFFFu;
  for (char ch : data) c = table[(c ^ uint8_t(ch)) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

// A zip of stored (uncompressed) entries, as the OPC container of 3MF allows.
std::string stored_zip(const std::vector<std::pair<std::string, std::string>>& entries) {
  std::string out, central;
  for (const auto& [name, data] : entries) {
    const uint32_t offset = uint32_t(out.size()), crc = crc32(data), size = uint32_t(data.size());
    put<uint32_t>(out, 0x04034b50);
    for (uint16_t v : {20, 0, 0, 0, 0x21})
      put<uint16_t>(out, v);  // version, flags, method, time, date
    for (uint32_t v : {crc, size, size}) put<uint32_t>(out, v);
    put<uint16_t>(out, uint16_t(name.size()));
    put<uint16_t>(out, 0);
    out += name + data;
    put<uint32_t>(central, 0x02014b50);
    for (uint16_t v : {20, 20, 0, 0, 0, 0x21}) put<uint16_t>(central, v);
    for (uint32_t v : {crc, size, size}) put<uint32_t>(central, v);
    for (uint16_t v : {uint16_t(name.size()), uint16_t(0), uint16_t(0), uint16_t(0), uint16_t(0)})
      put<uint16_t>(central, v);
    put<uint32_t>(central, 0);
    put<uint32_t>(central, offset);
    central += name;
  }
  const uint32_t central_offset = uint32_t(out.size());
  out += central;
  put<uint32_t>(out, 0x06054b50);
  for (uint16_t v : {uint16_t(0), uint16_t(0), uint16_t(entries.size()), uint16_t(entries.size())})
    put<uint16_t>(out, v);
  put<uint32_t>(out, uint32_t(central.size()));
  put<uint32_t>(out, central_offset);
  put<uint16_t>(out, 0);
  return out;
}

std::string threemf_zip(const std::string& model) {
  return stored_zip({
      {"[Content_Types].xml",
       R"(<?xml version="1.0" encoding="UTF-8"?>
<Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types"><Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/><Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/></Types>)"},
      {"_rels/.rels",
       R"(<?xml version="1.0" encoding="UTF-8"?>
<Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships"><Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/></Relationships>)"},
      {"3D/3dmodel.model", model},
  });
}

// ---- mutation -------------------------------------------------------------------------------

std::string mutate(std::string s, std::mt19937_64& rng) {
  auto pick = [&](size_t n) { return n == 0 ? size_t(0) : size_t(rng() % n); };
  static const char interesting_bytes[] = {'\0', '\xff', '"', '<', '>', '\x01', '\x1b', '-',
                                           'e',  '9',    ',', '{', '}', '[',    '\n',   ' '};
  static const char* interesting_numbers[] = {
      "e",   "-1",         "4294967296",           "1e308",  "0",      "99999999", "-0", "nan",
      "inf", "2147483648", "18446744073709551615", "1e-320", "3.4e39", ""};
  const int edits = 1 + int(pick(3));
  for (int e = 0; e < edits && !s.empty(); ++e) {
    switch (pick(9)) {
      case 0:  // flip bits
        for (int k = 0, n = 1 + int(pick(8)); k < n; ++k) s[pick(s.size())] ^= char(1 << pick(8));
        break;
      case 1:
        s[pick(s.size())] = interesting_bytes[pick(sizeof interesting_bytes)];
        break;
      case 2: {  // delete a span
        size_t at = pick(s.size()), n = 1 + pick(std::min<size_t>(64, s.size() - at));
        s.erase(at, n);
        break;
      }
      case 3: {  // repeat a span
        size_t at = pick(s.size()), n = 1 + pick(std::min<size_t>(256, s.size() - at));
        std::string span = s.substr(at, n);
        for (int k = 0, times = 1 + int(pick(16)); k < times; ++k) s.insert(at, span);
        break;
      }
      case 4:
      case 5: {  // a number token replaced
        std::vector<size_t> starts;
        for (size_t i = 0; i < s.size(); ++i)
          if (std::isdigit(uint8_t(s[i])) && (i == 0 || !std::isdigit(uint8_t(s[i - 1]))))
            starts.push_back(i);
        if (starts.empty()) break;
        size_t at = starts[pick(starts.size())], end = at;
        while (end < s.size() && (std::isdigit(uint8_t(s[end])) || s[end] == '.')) ++end;
        s.replace(at, end - at, interesting_numbers[pick(std::size(interesting_numbers))]);
        break;
      }
      case 6: {  // a 32-bit word set to a huge length
        if (s.size() < 4) break;
        const uint32_t words[] = {0x80000000u, 0xffffffffu, 0x7fffffffu, 0x10000u, 0};
        uint32_t w = words[pick(std::size(words))];
        size_t at = pick(s.size() - 3) & ~size_t(3);
        std::memcpy(&s[at], &w, 4);
        break;
      }
      case 7: {  // an interesting byte inserted
        s.insert(pick(s.size()), 1, interesting_bytes[pick(sizeof interesting_bytes)]);
        break;
      }
      default:  // cut short
        s.resize(pick(s.size()));
        break;
    }
  }
  return s;
}

// ---- running --------------------------------------------------------------------------------

constexpr double kTimeLimit = 240;  // beyond the guard's own 180 s of wall-clock time

// `git-meshlog summary <file>`, its stdout captured, its stderr thrown away.
meshlog::ChildResult summarise(const std::string& binary, const fs::path& file) {
  meshlog::ChildOptions o;
  o.argv = {binary, "summary", file.string()};
  o.out = meshlog::ChildOutput::capture;
  o.err = meshlog::ChildOutput::discard;
  o.timeout_ms = int(kTimeLimit * 1000);
  return meshlog::run_child(o);
}

struct Tally {
  int mutants = 0, ok = 0, unreadable = 0, other_exit = 0, crashed = 0, over_time = 0;
  int importer_crashed = 0, importer_limit = 0;  // of `unreadable`: what the guard caught
  double slowest = 0;
  long max_rss_kib = 0;
};

}  // namespace

int main(int argc, char** argv) {
  int mutants = 800, jobs = 2;
  uint64_t seed = 11;
  std::string keep;
  std::string binary = (fs::path(argv[0]).parent_path() / "git-meshlog").string();
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string_view a = argv[i];
    if (a == "--mutants")
      mutants = std::atoi(argv[i + 1]);
    else if (a == "--seed")
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (a == "--jobs")
      jobs = std::max(1, std::atoi(argv[i + 1]));
    else if (a == "--keep")
      keep = argv[i + 1];
    else if (a == "--binary")
      binary = argv[i + 1];
    else {
      std::fprintf(stderr,
                   "usage: bench-fuzz_assimp [--mutants N] [--seed S] [--jobs J] "
                   "[--keep DIR] [--binary PATH]\n");
      return 2;
    }
  }
  const fs::path dir = fs::temp_directory_path() / fmt::format("meshlog-fuzz-{}", getpid());
  fs::create_directories(dir);

  struct Seed {
    std::string format, extension, bytes;
  };
  const std::vector<Seed> seeds = {{"COLLADA", "dae", collada_seed()},
                                   {"glTF", "gltf", gltf_seed()},
                                   {"GLB", "glb", glb_seed()},
                                   {"FBX", "fbx", fbx_seed()},
                                   {"3MF", "3mf", threemf_zip(threemf_model())}};
  std::mt19937_64 rng(seed);
  std::vector<std::pair<std::string, fs::path>> work;  // format, file
  for (const Seed& s : seeds) {
    // The seed itself first: it should read.
    for (int m = 0; m <= mutants; ++m) {
      std::string bytes = s.bytes;
      if (m > 0) {
        bytes = s.format == "3MF" && rng() % 2 ? threemf_zip(mutate(threemf_model(), rng))
                                               : mutate(s.bytes, rng);
      }
      fs::path file = dir / fmt::format("{}-{:05}.{}", s.extension, m, s.extension);
      std::ofstream(file, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
      work.emplace_back(s.format, file);
    }
  }

  std::vector<std::pair<std::string, Tally>> tallies;
  for (const Seed& s : seeds) tallies.emplace_back(s.format, Tally{});
  auto tally_of = [&](const std::string& f) -> Tally& {
    for (auto& [name, t] : tallies)
      if (name == f) return t;
    std::abort();
  };
  std::vector<std::string> bad;
  std::mutex lock;  // over the tallies, `bad`, stdout and `next`
  size_t next = 0;
  const auto began = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (;;) {
      size_t i;
      {
        std::lock_guard hold(lock);
        if (next == work.size()) return;
        i = next++;
      }
      const auto& [format, file] = work[i];
      meshlog::ChildResult r = summarise(binary, file);
      std::lock_guard hold(lock);
      Tally& t = tally_of(format);
      const bool is_seed = file.stem().string().ends_with("-00000");
      if (!is_seed) ++t.mutants;
      const double seconds = r.wall_ms / 1e3;
      t.slowest = std::max(t.slowest, seconds);
      t.max_rss_kib = std::max(t.max_rss_kib, r.max_rss_kib);
      const bool crashed = r.signal != 0 && !r.timed_out;
      if (is_seed) {
        // "format …" and "parts …": the seed must read, with its parts.
        const size_t second = r.out.find('\n', r.out.find('\n') + 1);
        std::string head = r.out.substr(0, second);
        std::replace(head.begin(), head.end(), '\n', ',');
        std::printf("seed %-8s %s\n", format.c_str(), head.c_str());
      } else if (r.timed_out) {
        ++t.over_time;
      } else if (crashed) {
        ++t.crashed;
      } else if (r.exit_code != 0) {
        ++t.other_exit;
      } else if (r.out.starts_with("format ")) {
        ++t.ok;
      } else {
        ++t.unreadable;
        if (r.out.find("crashed on this file") != std::string::npos) ++t.importer_crashed;
        if (r.out.find("needed more than") != std::string::npos ||
            r.out.find("did not finish within") != std::string::npos)
          ++t.importer_limit;
      }
      if (!is_seed && (r.timed_out || crashed)) {
        bad.push_back(fmt::format("{} {} ({})", format, file.filename().string(),
                                  r.timed_out ? "over time" : strsignal(r.signal)));
        if (!keep.empty()) {
          fs::create_directories(keep);
          fs::copy_file(file, fs::path(keep) / file.filename(),
                        fs::copy_options::overwrite_existing);
        }
      }
    }
  };
  std::vector<std::thread> workers;
  for (int j = 0; j < jobs; ++j) workers.emplace_back(worker);
  for (std::thread& w : workers) w.join();
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();

  std::printf("\n%-8s %8s %6s %11s %8s %8s %6s %8s %10s %10s %12s\n", "format", "mutants", "ok",
              "unreadable", "(caught", "limit)", "other", "crashed", "over time", "slowest",
              "peak RSS");
  Tally all;
  for (const auto& [name, t] : tallies) {
    std::printf("%-8s %8d %6d %11d %8d %8d %6d %8d %10d %9.2fs %9ld KiB\n", name.c_str(), t.mutants,
                t.ok, t.unreadable, t.importer_crashed, t.importer_limit, t.other_exit, t.crashed,
                t.over_time, t.slowest, t.max_rss_kib);
    all.mutants += t.mutants;
    all.ok += t.ok;
    all.unreadable += t.unreadable;
    all.importer_crashed += t.importer_crashed;
    all.importer_limit += t.importer_limit;
    all.other_exit += t.other_exit;
    all.crashed += t.crashed;
    all.over_time += t.over_time;
    all.slowest = std::max(all.slowest, t.slowest);
    all.max_rss_kib = std::max(all.max_rss_kib, t.max_rss_kib);
  }
  std::printf("%-8s %8d %6d %11d %8d %8d %6d %8d %10d %9.2fs %9ld KiB\n", "all", all.mutants,
              all.ok, all.unreadable, all.importer_crashed, all.importer_limit, all.other_exit,
              all.crashed, all.over_time, all.slowest, all.max_rss_kib);
  std::printf("%.0f s in all, %d at a time, seed %llu\n", total, jobs,
              static_cast<unsigned long long>(seed));
  for (const std::string& b : bad) std::printf("bad: %s\n", b.c_str());
  fs::remove_all(dir);
  return bad.empty() ? 0 : 1;
}
