// Based on: the paper's §3.2 "a collection of consecutive models is loaded" and §4 (components are
// what the artist modelled, so OBJ's `o`/`g` part names are kept); OBJ as in Wavefront's "Object
// Files (.obj)" appendix B of the Advanced Visualizer manual.
#include "io/read_obj.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <limits>
#include <string>
#include <unordered_map>

#include "io/text_cursor.hpp"
#include "util/parallel.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace meshlog {
namespace {

constexpr uint32_t kNoName = std::numeric_limits<uint32_t>::max();
// A face before its piece's first `o`/`g`: named by whatever the pieces before left in force.
constexpr uint32_t kInherited = kNoName - 1;

// Below this size a file is read on one thread: starting threads would cost more than it saves.
constexpr size_t kParallelBytes = size_t{1} << 20;

// A run of whole statements: [begin, end), where begin is the start of the text or follows a
// '\n' that no `\` continues, so no statement crosses into the next piece.
struct Piece {
  const char* begin;
  const char* end;
};

struct PieceCounts {
  size_t vertices = 0;
  size_t triangles = 0;
  size_t newlines = 0;
  bool named = false;
};

// Whether the line that ends just before `nl` (a '\n') ends with `\` and blanks: a continuation.
bool continued(const char* begin, const char* nl) {
  const char* q = nl;
  while (q != begin && is_blank(q[-1])) --q;
  return q != begin && q[-1] == '\\';
}

// The words (runs of non-blanks) that start in [p, stop) before any '#', 16 bytes at a time:
// leaves `p` at the '#' or within 16 bytes of `stop` (the caller counts the rest byte by byte)
// and `blank_before` saying whether the byte before `p` is blank.
size_t count_words(const char*& p, const char* stop, bool& blank_before) {
  size_t words = 0;
#if defined(__SSE2__)
  const __m128i space = _mm_set1_epi8(' '), tab = _mm_set1_epi8('\t'), cr = _mm_set1_epi8('\r'),
                ff = _mm_set1_epi8('\f'), vt = _mm_set1_epi8('\v'), hash = _mm_set1_epi8('#');
  while (stop - p >= 16) {
    const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
    const __m128i blank =
        _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi8(c, space), _mm_cmpeq_epi8(c, tab)),
                     _mm_or_si128(_mm_cmpeq_epi8(c, cr),
                                  _mm_or_si128(_mm_cmpeq_epi8(c, ff), _mm_cmpeq_epi8(c, vt))));
    const unsigned blanks = unsigned(_mm_movemask_epi8(blank));
    const unsigned comment = unsigned(_mm_movemask_epi8(_mm_cmpeq_epi8(c, hash)));
    const unsigned before = comment ? (1u << std::countr_zero(comment)) - 1 : 0xFFFFu;
    const unsigned starts = ~blanks & ((blanks << 1) | unsigned(blank_before)) & before;
    words += size_t(std::popcount(starts));
    if (comment) {
      p += std::countr_zero(comment);
      return words;
    }
    blank_before = (blanks >> 15) & 1;
    p += 16;
  }
#else
  (void)p, (void)stop, (void)blank_before;
#endif
  return words;
}

// A quick pass that counts `v` lines and face corners, so the parse writes into buffers sized
// once: growing vectors by doubling would cost up to 3x the final size at the moment of copying,
// and the pieces read in parallel need to know where their vertices and triangles go. The counts
// are exact for every file the parse accepts whose continuations end a line with `\` (a standalone
// `\` is not a corner); they can only be too large otherwise, and they come from the bytes
// themselves, so they never exceed what the file justifies. `named`: some line starts with the
// word `o` or `g`.
PieceCounts count_statements(Piece piece) {
  PieceCounts counts;
  const char* p = piece.begin;
  const char* end = piece.end;
  auto names_part = [&](const char* q) {  // a line whose first word is `o` or `g`
    return (*q == 'o' || *q == 'g') && (end - q == 1 || is_blank(q[1]) || q[1] == '\n');
  };
  while (p < end) {
    while (p < end && is_blank(*p)) ++p;
    if (p == end) break;
    counts.named |= names_part(p);
    if (end - p >= 2 && is_blank(p[1])) {
      if (*p == 'v') {
        ++counts.vertices;
      } else if (*p == 'f') {
        // Corners are words: count the non-blanks after a blank, over continued lines.
        size_t corners = 0;
        for (++p;;) {
          const void* nl = std::memchr(p, '\n', static_cast<size_t>(end - p));
          const char* stop = nl ? static_cast<const char*>(nl) : end;
          const char* examined = p;
          bool blank_before = true;
          corners += count_words(p, stop, blank_before);
          for (; p < stop && *p != '#'; ++p) {  // a comment ends the face
            const bool blank = is_blank(*p);
            corners += blank_before & !blank;
            blank_before = blank;
          }
          if (p != stop || !nl || !continued(examined, stop)) break;
          // The line goes on after its `\`, which was counted as a corner when it stands alone.
          const char* slash = stop;
          while (is_blank(slash[-1])) --slash;
          --slash;
          if (slash == examined || is_blank(slash[-1])) --corners;
          p = stop + 1;
          ++counts.newlines;
          const char* q = p;
          while (q < end && is_blank(*q)) ++q;
          if (q < end) counts.named |= names_part(q);  // generous: a face does not name parts
        }
        if (corners >= 3) counts.triangles += corners - 2;
      }
    }
    const void* nl = p < end ? std::memchr(p, '\n', static_cast<size_t>(end - p)) : nullptr;
    p = nl ? static_cast<const char*>(nl) + 1 : end;
    counts.newlines += nl != nullptr;
  }
  return counts;
}

// Cuts the text into about `wanted` pieces of similar size.
std::vector<Piece> cut_pieces(std::string_view bytes, size_t wanted) {
  std::vector<Piece> pieces;
  const char* begin = bytes.data();
  const char* end = begin + bytes.size();
  const char* start = begin;
  for (size_t k = 1; k < wanted && start < end; ++k) {
    const char* target = begin + bytes.size() / wanted * k;
    const char* cut = std::max(target, start);
    while (true) {
      const void* nl = cut < end ? std::memchr(cut, '\n', static_cast<size_t>(end - cut)) : nullptr;
      if (!nl) {
        cut = end;
        break;
      }
      cut = static_cast<const char*>(nl);
      if (!continued(start, cut)) {
        ++cut;
        break;
      }
      ++cut;
    }
    if (cut >= end) break;
    pieces.push_back({start, cut});
    start = cut;
  }
  pieces.push_back({start, end});
  return pieces;
}

// A `\` at the end of a line joins the next line to this statement. Before every number: the
// common case, no `\`, is inlined.
void skip_continued_lines(TextCursor& in);
[[gnu::always_inline]] inline void skip_continuations(TextCursor& in) {
  in.skip_blanks();
  if (in.p != in.end && *in.p == '\\') skip_continued_lines(in);
}

void skip_continued_lines(TextCursor& in) {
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

// Where one piece's statements go: its vertices to mesh.positions[vertex_base ...] (room for
// vertex_room of them), its triangles (and, when names are kept, their names) likewise. The one
// piece of a serial read may grow the vectors past the room; the pieces of a parallel read may
// not (they would overwrite the next piece's).
struct Slots {
  Mesh& mesh;
  size_t vertex_base, vertex_room;
  size_t triangle_base, triangle_room;
  bool named;
  bool may_grow;
};

struct PieceResult {
  size_t vertices = 0;
  size_t triangles = 0;
  std::vector<std::string> names;  // `o`/`g` names in the order the piece first uses them
  uint32_t last_name = kInherited;  // index into names in force at the end, or kInherited
  bool overflow = false;            // more statements than the room: the counts were not exact
  size_t error_line = 0;            // the first error, when error is not empty
  std::string error;
};

// Parses the statements of one piece, whose first line is line `first_line` of the file.
PieceResult parse_piece(Piece piece, size_t first_line, Slots& out) {
  PieceResult result;
  std::unordered_map<std::string, uint32_t> name_index;
  uint32_t current_name = kInherited;
  Mesh& mesh = out.mesh;

  TextCursor in(std::string_view(piece.begin, static_cast<size_t>(piece.end - piece.begin)));
  in.line = first_line;
  auto fail = [&](size_t line, std::string what) {
    result.error_line = line;
    result.error = std::move(what);
    return std::move(result);
  };
  auto grow = [&](auto& v, size_t& room) {
    v.resize(std::max<size_t>(16, 2 * v.size()));
    room = v.size();
  };

  for (; !in.at_end(); in.next_line()) {
    size_t line = in.line;
    std::string_view keyword = in.word();
    if (keyword == "v") {
      double xyz[3];
      for (double& c : xyz) {
        skip_continuations(in);  // and the blanks
        if (!in.number_here(c, "\\")) return fail(line, "vertex needs three numbers x y z");
      }
      if (!all_finite(xyz[0], xyz[1], xyz[2])) return fail(line, "non-finite vertex coordinate");
      if (out.vertex_base + result.vertices >= std::numeric_limits<uint32_t>::max()) {
        return fail(line, "too many vertices");
      }
      if (result.vertices == out.vertex_room) {
        if (!out.may_grow) {
          result.overflow = true;
          return result;
        }
        grow(mesh.positions, out.vertex_room);
      }
      mesh.positions[out.vertex_base + result.vertices++] = Vec3(xyz[0], xyz[1], xyz[2]);
    } else if (keyword == "f") {
      const int64_t count = static_cast<int64_t>(out.vertex_base + result.vertices);
      uint32_t first = 0, previous = 0;
      size_t corners = 0;
      while (true) {
        skip_continuations(in);                                   // and the blanks
        if (in.at_end() || *in.p == '\n' || *in.p == '#') break;  // a comment ends the face
        int64_t index;
        if (!in.integer_here(index, "/\\")) {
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
          if (result.triangles == out.triangle_room) {
            if (!out.may_grow) {
              result.overflow = true;
              return result;
            }
            grow(mesh.triangles, out.triangle_room);
            if (out.named) mesh.triangle_names.resize(mesh.triangles.size());
          }
          const size_t t = out.triangle_base + result.triangles++;
          mesh.triangles[t] = {first, previous, v};
          if (out.named) mesh.triangle_names[t] = current_name;
        }
        previous = v;
        ++corners;
      }
      if (corners < 3) return fail(line, fmt::format("face has {} corners, needs 3", corners));
    } else if (keyword == "o" || keyword == "g") {
      if (!out.named) {  // the counts missed a name: only the serial read can place it
        result.overflow = true;
        return result;
      }
      // `g` without a name is OBJ's way back to the default group.
      std::string name(in.rest_of_line());
      if (name.empty()) name = "default";
      auto [it, inserted] =
          name_index.emplace(std::move(name), static_cast<uint32_t>(result.names.size()));
      if (inserted) result.names.push_back(it->first);
      current_name = it->second;
    }
    // Anything else (comments, vt, vn, usemtl, ...) carries no geometry: skip the line.
  }
  result.last_name = current_name;
  return result;
}

}  // namespace

LoadResult read_obj(std::string_view bytes, size_t pieces_wanted) {
  const std::vector<Piece> pieces = cut_pieces(bytes, std::max<size_t>(1, pieces_wanted));
  const size_t n = pieces.size();
  std::vector<PieceCounts> counts(n);
  parallel_for(n, [&](size_t k) { counts[k] = count_statements(pieces[k]); });

  LoadResult result;
  Mesh& mesh = result.mesh;
  mesh.format = "obj";
  bool named = false;
  size_t vertices = 0, triangles = 0;
  for (const PieceCounts& c : counts) {
    named |= c.named;
    vertices += c.vertices;
    triangles += c.triangles;
  }
  // Sized once; the pieces fill them in place. Vec3 has no initialisation to pay for; the
  // indices are zeroed once.
  mesh.positions.resize(vertices);
  mesh.triangles.resize(triangles);
  if (named) mesh.triangle_names.resize(triangles);

  std::vector<Slots> slots;
  slots.reserve(n);
  size_t vertex_base = 0, triangle_base = 0, first_line = 1;
  std::vector<size_t> first_lines(n);
  for (size_t k = 0; k < n; ++k) {
    slots.push_back({mesh, vertex_base, counts[k].vertices, triangle_base, counts[k].triangles,
                     named, n == 1});
    first_lines[k] = first_line;
    vertex_base += counts[k].vertices;
    triangle_base += counts[k].triangles;
    first_line += counts[k].newlines;
  }
  std::vector<PieceResult> parsed(n);
  parallel_for(n, [&](size_t k) { parsed[k] = parse_piece(pieces[k], first_lines[k], slots[k]); });

  // In file order, as the serial read meets them: the first error wins, provided every piece
  // before it held exactly its counted statements (so its vertex numbers were right).
  for (size_t k = 0; k < n; ++k) {
    const PieceResult& r = parsed[k];
    if (!r.error.empty()) {
      LoadResult failed;
      failed.error = fmt::format("obj: line {}: {}", r.error_line, r.error);
      failed.mesh.format = "obj";
      return failed;
    }
    if (n > 1 && (r.overflow || r.vertices != counts[k].vertices ||
                  r.triangles != counts[k].triangles)) {
      result = LoadResult{};  // counts off (an odd continuation): read it in one piece
      return read_obj(bytes, 1);
    }
  }
  if (n == 1) {
    mesh.positions.resize(parsed[0].vertices);
    mesh.triangles.resize(parsed[0].triangles);
    if (named) mesh.triangle_names.resize(parsed[0].triangles);
  }

  // Names are numbered in the order the file first uses them, over all pieces.
  std::unordered_map<std::string, uint32_t> name_index;
  uint32_t current_name = kNoName;
  bool unnamed_faces = false;
  for (size_t k = 0; k < n && named; ++k) {
    PieceResult& r = parsed[k];
    std::vector<uint32_t> global(r.names.size());
    for (size_t i = 0; i < r.names.size(); ++i) {
      auto [it, inserted] =
          name_index.emplace(std::move(r.names[i]), static_cast<uint32_t>(mesh.names.size()));
      if (inserted) mesh.names.push_back(it->first);
      global[i] = it->second;
    }
    uint32_t* names = mesh.triangle_names.data() + slots[k].triangle_base;
    for (size_t t = 0; t < r.triangles; ++t) {
      names[t] = names[t] == kInherited ? current_name : global[names[t]];
      unnamed_faces |= names[t] == kNoName;
    }
    if (r.last_name != kInherited) current_name = global[r.last_name];
  }

  if (mesh.names.empty()) {
    mesh.triangle_names = {};
  } else if (unnamed_faces) {
    auto [it, inserted] = name_index.emplace("default", static_cast<uint32_t>(mesh.names.size()));
    if (inserted) mesh.names.push_back(it->first);
    for (uint32_t& name : mesh.triangle_names) {
      if (name == kNoName) name = it->second;
    }
  }
  return result;
}

LoadResult read_obj(std::string_view bytes) {
  const size_t pieces = bytes.size() < kParallelBytes ? 1 : 4 * max_threads();
  return read_obj(bytes, pieces);
}

}  // namespace meshlog
