// Based on: the paper's §3.2 "a collection of consecutive models is loaded"; OFF as documented
// with Geomview ("OFF files", Geomview manual §4.2.5).
#include "io/read_off.hpp"

#include <fmt/format.h>

#include <limits>
#include <string>

#include "io/text_cursor.hpp"

namespace meshlog {

LoadResult read_off(std::string_view bytes) {
  LoadResult result;
  Mesh& mesh = result.mesh;
  mesh.format = "off";
  TextCursor in(bytes);
  auto fail = [&](std::string what) {
    result.error = fmt::format("off: line {}: {}", in.line, what);
    result.mesh = Mesh{};
    result.mesh.format = "off";
    return result;
  };

  in.skip_space('#');
  std::string_view magic = in.word();
  if (magic.size() < 3 || magic.substr(magic.size() - 3) != "OFF") {
    return fail(fmt::format("expected an OFF header, found '{}'", magic.substr(0, 40)));
  }
  // 4OFF carries 4D points and nOFF a dimension, neither of which is a 3D model.
  std::string_view prefix = magic.substr(0, magic.size() - 3);
  for (char c : prefix) {
    if (c != 'C' && c != 'N' && c != 'S' && c != 'T') {
      return fail(fmt::format("unsupported OFF variant '{}'", magic.substr(0, 40)));
    }
  }
  TextCursor peek = in;
  if (peek.word() == "BINARY") return fail("binary OFF is not supported");

  int64_t counts[3];
  for (int64_t& c : counts) {
    in.skip_space('#');
    if (!in.integer(c) || c < 0) return fail("expected vertex, face and edge counts");
  }
  in.next_line();

  // "0 0 0\n" is the shortest vertex line; refuse counts the remaining bytes cannot hold before
  // reserving for them.
  auto remaining = [&] { return static_cast<uint64_t>(in.end - in.p); };
  const uint64_t vertex_count = static_cast<uint64_t>(counts[0]);
  if (vertex_count > (remaining() + 1) / 6 ||
      vertex_count >= std::numeric_limits<uint32_t>::max()) {
    return fail(
        fmt::format("{} vertices cannot fit in the {} bytes left", vertex_count, remaining()));
  }
  mesh.positions.reserve(vertex_count);
  for (uint64_t i = 0; i < vertex_count; ++i) {
    in.skip_space('#');
    double xyz[3];
    for (double& c : xyz) {
      if (!in.number(c)) return fail(fmt::format("vertex {} needs three numbers x y z", i));
    }
    if (!all_finite(xyz[0], xyz[1], xyz[2])) return fail("non-finite vertex coordinate");
    mesh.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
    in.next_line();  // normals, colours or texture coordinates may follow
  }

  const uint64_t face_count = static_cast<uint64_t>(counts[1]);
  if (face_count > (remaining() + 1) / 8) {  // "3 0 1 2\n"
    return fail(fmt::format("{} faces cannot fit in the {} bytes left", face_count, remaining()));
  }
  mesh.triangles.reserve(face_count);
  for (uint64_t i = 0; i < face_count; ++i) {
    in.skip_space('#');
    int64_t n;
    if (!in.integer(n)) return fail(fmt::format("face {} needs a vertex count", i));
    if (n < 3) return fail(fmt::format("face {} has {} vertices, needs 3", i, n));
    uint32_t first = 0, previous = 0;
    for (int64_t k = 0; k < n; ++k) {
      int64_t index;
      if (!in.integer(index)) return fail(fmt::format("face {} has a bad or missing index", i));
      if (index < 0 || static_cast<uint64_t>(index) >= vertex_count) {
        return fail(fmt::format("face index {} out of range ({} vertices)", index, vertex_count));
      }
      uint32_t v = static_cast<uint32_t>(index);
      if (k == 0) first = v;
      if (k >= 2) mesh.triangles.push_back({first, previous, v});
      previous = v;
    }
    in.next_line();  // an optional colour follows the indices
  }
  return result;
}

}  // namespace meshlog
