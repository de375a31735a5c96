// Based on: the paper's §3.2 "a collection of consecutive models is loaded" and §4 (components are
// what the artist modelled, so OBJ's `o`/`g` part names are kept); OBJ as in Wavefront's "Object
// Files (.obj)" appendix B of the Advanced Visualizer manual.
#include "io/read_obj.hpp"

#include <fmt/format.h>

#include <cstring>
#include <limits>
#include <string>
#include <unordered_map>

#include "io/reserve_pages.hpp"
#include "io/text_cursor.hpp"

namespace meshlog {
namespace {

constexpr uint32_t kNoName = std::numeric_limits<uint32_t>::max();

struct ObjCounts {
  size_t vertices = 0;
  size_t triangles = 0;
  bool named = false;
};

// A quick pass that counts `v` lines and face corners, so the parse reserves exactly what it
// needs: growing vectors by doubling would cost up to 3x the final size at the moment of copying.
// The counts come from the bytes themselves, so they can never exceed what the file justifies.
ObjCounts count_statements(std::string_view bytes) {
  ObjCounts counts;
  const char* p = bytes.data();
  const char* end = p + bytes.size();
  while (p < end) {
    while (p < end && is_blank(*p)) ++p;
    if (end - p >= 2 && is_blank(p[1])) {
      if (*p == 'v') {
        ++counts.vertices;
      } else if (*p == 'f') {
        // Corners are words: count the non-blanks after a blank.
        const void* nl = std::memchr(p, '\n', static_cast<size_t>(end - p));
        const char* stop = nl ? static_cast<const char*>(nl) : end;
        size_t corners = 0;
        bool blank_before = true;
        for (++p; p < stop && *p != '#'; ++p) {  // a comment ends the face
          const bool blank = is_blank(*p);
          corners += blank_before & !blank;
          blank_before = blank;
        }
        if (corners >= 3) counts.triangles += corners - 2;
      } else if (*p == 'o' || *p == 'g') {
        counts.named = true;
      }
    }
    const void* nl = p < end ? std::memchr(p, '\n', static_cast<size_t>(end - p)) : nullptr;
    p = nl ? static_cast<const char*>(nl) + 1 : end;
  }
  return counts;
}

// A `\` at the end of a line joins the next line to this statement.
void skip_continuations(TextCursor& in) {
  while (true) {
    in.skip_blanks();
    if (in.p == in.end || *in.p != '\\') return;
    const char* q = in.p + 1;
    while (q != in.end && is_blank(*q)) ++q;
    if (q == in.end) {
      in.p = q;
      return;
    }
    if (*q != '\n') return;
    in.p = q + 1;
    ++in.line;
  }
}

}  // namespace

LoadResult read_obj(std::string_view bytes) {
  LoadResult result;
  Mesh& mesh = result.mesh;
  mesh.format = "obj";
  ObjCounts counts = count_statements(bytes);
  reserve_pages(mesh.positions, counts.vertices);
  reserve_pages(mesh.triangles, counts.triangles);
  if (counts.named) reserve_pages(mesh.triangle_names, counts.triangles);

  std::unordered_map<std::string, uint32_t> name_index;
  uint32_t current_name = kNoName;
  bool unnamed_faces = false;

  TextCursor in(bytes);
  auto fail = [&](size_t line, std::string what) {
    result.error = fmt::format("obj: line {}: {}", line, what);
    result.mesh = Mesh{};
    result.mesh.format = "obj";
    return result;
  };

  for (; !in.at_end(); in.next_line()) {
    size_t line = in.line;
    std::string_view keyword = in.word();
    if (keyword == "v") {
      double xyz[3];
      for (double& c : xyz) {
        skip_continuations(in);
        if (!in.number(c, "\\")) return fail(line, "vertex needs three numbers x y z");
      }
      if (!all_finite(xyz[0], xyz[1], xyz[2])) return fail(line, "non-finite vertex coordinate");
      if (mesh.positions.size() >= std::numeric_limits<uint32_t>::max()) {
        return fail(line, "too many vertices");
      }
      mesh.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
    } else if (keyword == "f") {
      const int64_t count = static_cast<int64_t>(mesh.positions.size());
      uint32_t first = 0, previous = 0;
      size_t corners = 0;
      while (true) {
        skip_continuations(in);
        if (in.at_eol() || *in.p == '#') break;  // a trailing comment ends the face
        int64_t index;
        if (!in.integer(index, "/\\")) {
          return fail(line, fmt::format("bad face corner '{}'", in.word().substr(0, 40)));
        }
        // Only the position index matters; "/vt/vn" after it is skipped.
        while (in.p != in.end && *in.p != '\n' && !is_blank(*in.p) && *in.p != '\\') ++in.p;
        if (index == 0) return fail(line, "face index 0 (OBJ indices start at 1)");
        int64_t resolved = index > 0 ? index - 1 : count + index;
        if (resolved < 0 || resolved >= count) {
          return fail(line, fmt::format("face index {} out of range ({} vertices)", index, count));
        }
        uint32_t v = static_cast<uint32_t>(resolved);
        if (corners == 0) {
          first = v;
        } else if (corners >= 2) {
          mesh.triangles.push_back({first, previous, v});
          mesh.triangle_names.push_back(current_name);
        }
        previous = v;
        ++corners;
      }
      if (corners < 3) return fail(line, fmt::format("face has {} corners, needs 3", corners));
      if (current_name == kNoName) unnamed_faces = true;
    } else if (keyword == "o" || keyword == "g") {
      // `g` without a name is OBJ's way back to the default group.
      std::string name(in.rest_of_line());
      if (name.empty()) name = "default";
      auto [it, inserted] =
          name_index.emplace(std::move(name), static_cast<uint32_t>(mesh.names.size()));
      if (inserted) mesh.names.push_back(it->first);
      current_name = it->second;
    }
    // Anything else (comments, vt, vn, usemtl, ...) carries no geometry: skip the line.
  }

  if (mesh.names.empty()) {
    mesh.triangle_names = {};
  } else if (unnamed_faces) {
    auto [it, inserted] = name_index.emplace("default", static_cast<uint32_t>(mesh.names.size()));
    if (inserted) mesh.names.push_back(it->first);
    for (uint32_t& n : mesh.triangle_names) {
      if (n == kNoName) n = it->second;
    }
  }
  return result;
}

}  // namespace meshlog
