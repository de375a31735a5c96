// Based on: the paper's §3.2 "a collection of consecutive models is loaded" — keyframes arrive as
// interchange files; STL as specified by 3D Systems' StereoLithography Interface Specification
// (1989): an 80-byte header, a uint32 facet count and 50-byte facets, or the ASCII solid form.
#include "io/read_stl.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <limits>
#include <string>
#include <unordered_map>

#include "io/text_cursor.hpp"

namespace meshlog {
namespace {

constexpr size_t kHeaderBytes = 84;
constexpr size_t kFacetBytes = 50;

uint32_t read_u32_le(const char* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  if constexpr (std::endian::native == std::endian::big) v = __builtin_bswap32(v);
  return v;
}

float read_f32_le(const char* p) {
  return std::bit_cast<float>(read_u32_le(p));
}

LoadResult read_binary(std::string_view bytes, uint64_t count) {
  LoadResult result;
  Mesh& mesh = result.mesh;
  mesh.format = "stl";
  // The size check in the caller bounds `count` by the bytes present, so this reserve is at most
  // (72 + 12) / 50 = 1.7x the file.
  mesh.positions.reserve(3 * count);
  mesh.triangles.reserve(count);
  const char* facet = bytes.data() + kHeaderBytes;
  for (uint64_t f = 0; f < count; ++f, facet += kFacetBytes) {
    const char* v = facet + 12;  // skip the normal: the analysis derives its own from positions
    for (int k = 0; k < 3; ++k, v += 12) {
      double x = read_f32_le(v), y = read_f32_le(v + 4), z = read_f32_le(v + 8);
      if (!all_finite(x, y, z)) {
        result.error = fmt::format("stl: byte {}: facet {} has a non-finite vertex coordinate",
                                   v - bytes.data(), f);
        return result;
      }
      mesh.positions.emplace_back(x, y, z);
    }
    uint32_t base = static_cast<uint32_t>(3 * f);
    mesh.triangles.push_back({base, base + 1, base + 2});
  }
  return result;
}

// Interns `name` into mesh.names, returning its index.
uint32_t intern(Mesh& mesh, std::unordered_map<std::string, uint32_t>& index, std::string name) {
  auto [it, inserted] = index.emplace(std::move(name), static_cast<uint32_t>(mesh.names.size()));
  if (inserted) mesh.names.push_back(it->first);
  return it->second;
}

LoadResult read_ascii(std::string_view bytes) {
  LoadResult result;
  Mesh& mesh = result.mesh;
  mesh.format = "stl";
  // The smallest 3-vertex facet text ("facet normal 0 0 0 outer loop" "vertex 0 0 0" x3 "endloop
  // endfacet", single-spaced) is 86 bytes, so this is an upper bound for ordinary files and costs
  // (72 + 12 + 4) / 80 = 1.1x the file.
  size_t max_facets = bytes.size() / 80 + 1;
  mesh.positions.reserve(3 * max_facets);
  mesh.triangles.reserve(max_facets);
  mesh.triangle_names.reserve(max_facets);
  std::unordered_map<std::string, uint32_t> name_index;

  TextCursor in(bytes);
  auto fail = [&](std::string what) {
    result.error = fmt::format("stl: line {}: {}", in.line, what);
    result.mesh = Mesh{};
    result.mesh.format = "stl";
    return result;
  };
  // Reads the next keyword, which may sit on a following line.
  auto keyword = [&]() {
    in.skip_space();
    return in.word();
  };

  size_t solids = 0;
  while (true) {
    std::string_view word = keyword();
    if (word.empty() && in.at_end()) break;
    if (!equals_nocase(word, "solid")) {
      return fail(fmt::format("expected 'solid', found '{}'", word.substr(0, 40)));
    }
    ++solids;
    uint32_t name = intern(mesh, name_index, std::string(in.rest_of_line()));
    bool closed = false;
    while (!closed) {
      if (!in.take("facet")) {
        word = keyword();
        if (word.empty() && in.at_end()) break;  // a missing endsolid at the end is tolerated
        if (equals_nocase(word, "endsolid")) {
          in.rest_of_line();
          closed = true;
          break;
        }
        return fail(fmt::format("expected 'facet' or 'endsolid', found '{}'", word.substr(0, 40)));
      }
      // "normal nx ny nz": the three words must be there, but the analysis derives normals
      // from positions, so they are skipped rather than parsed (a quarter of the numbers).
      if (!in.take("normal")) return fail("expected 'normal' after 'facet'");
      for (int k = 0; k < 3; ++k) {
        in.skip_space();
        if (in.word().empty()) return fail("bad facet normal");
      }
      if (!in.take("outer") || !in.take("loop")) return fail("expected 'outer loop'");
      // A loop normally has 3 vertices; more are fan-triangulated rather than rejected.
      uint32_t first = static_cast<uint32_t>(mesh.positions.size());
      size_t n = 0;
      while (true) {
        if (!in.take("vertex")) {
          if (in.take("endloop")) break;
          return fail(
              fmt::format("expected 'vertex' or 'endloop', found '{}'", keyword().substr(0, 40)));
        }
        double xyz[3];
        for (double& c : xyz) {
          in.skip_space();
          if (!in.number(c)) return fail("bad vertex coordinate");
        }
        if (!all_finite(xyz[0], xyz[1], xyz[2])) return fail("non-finite vertex coordinate");
        if (mesh.positions.size() >= std::numeric_limits<uint32_t>::max()) {
          return fail("too many vertices");
        }
        mesh.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
        ++n;
        if (n >= 3) {
          uint32_t last = static_cast<uint32_t>(mesh.positions.size() - 1);
          mesh.triangles.push_back({first, last - 1, last});
          mesh.triangle_names.push_back(name);
        }
      }
      if (n < 3) return fail(fmt::format("facet has {} vertices, needs 3", n));
      if (!in.take("endfacet")) return fail("expected 'endfacet'");
    }
    if (!closed) break;
  }
  if (solids == 0) return fail("no 'solid' found");
  // One anonymous solid carries no part information.
  if (mesh.names.size() == 1 && mesh.names[0].empty()) {
    mesh.names = {};
    mesh.triangle_names = {};
  }
  return result;
}

// Binary STL facets are raw floats, so control bytes (other than whitespace) in the first bytes
// mean the file was meant as binary, and an ASCII parse error there would only confuse.
bool looks_binary(std::string_view bytes) {
  size_t n = std::min<size_t>(bytes.size(), 512);
  for (size_t i = 0; i < n; ++i) {
    unsigned char c = static_cast<unsigned char>(bytes[i]);
    if (c == 0 || (c < 0x20 && c != '\n' && c != '\r' && c != '\t' && c != '\f' && c != '\v')) {
      return true;
    }
  }
  return false;
}

bool starts_with_solid(std::string_view bytes) {
  size_t i = 0;
  while (i < bytes.size() && (is_blank(bytes[i]) || bytes[i] == '\n')) ++i;
  return bytes.size() - i >= 5 && equals_nocase(bytes.substr(i, 5), "solid");
}

}  // namespace

LoadResult read_stl(std::string_view bytes) {
  if (bytes.size() >= kHeaderBytes) {
    uint64_t count = read_u32_le(bytes.data() + 80);
    // The size rule alone decides: the "solid" prefix is common in binary files too.
    if (kHeaderBytes + kFacetBytes * count == bytes.size()) return read_binary(bytes, count);
  }
  if (starts_with_solid(bytes) && !(bytes.size() >= kHeaderBytes && looks_binary(bytes))) {
    return read_ascii(bytes);
  }
  LoadResult result;
  if (bytes.size() < kHeaderBytes) {
    result.error = fmt::format(
        "stl: {} bytes is shorter than the 84-byte binary header and not ASCII STL", bytes.size());
    return result;
  }
  uint64_t count = read_u32_le(bytes.data() + 80);
  uint64_t facet_bytes = bytes.size() - kHeaderBytes;
  // Exporters that write the header before they know the count leave it 0: whole facets after
  // it are the count.
  if (count == 0 && facet_bytes % kFacetBytes == 0) {
    result = read_binary(bytes, facet_bytes / kFacetBytes);
    if (result.ok())
      result.warning = fmt::format("stl: the facet count is 0; read {} facets from the length",
                                   facet_bytes / kFacetBytes);
    return result;
  }
  // Padding, a trailing newline or an appended block after the last facet: the facets the
  // count names are all there.
  if (kHeaderBytes + kFacetBytes * count < bytes.size()) {
    uint64_t extra = bytes.size() - kHeaderBytes - kFacetBytes * count;
    result = read_binary(bytes, count);
    if (result.ok())
      result.warning = fmt::format("stl: {} byte{} after the last of the {} facets ignored", extra,
                                   extra == 1 ? "" : "s", count);
    return result;
  }
  result.error = fmt::format(
      "stl: byte 80: binary facet count {} needs {} bytes; the file is {} bytes shorter "
      "(truncated or corrupt)",
      count, kHeaderBytes + kFacetBytes * count, kHeaderBytes + kFacetBytes * count - bytes.size());
  return result;
}

}  // namespace meshlog
