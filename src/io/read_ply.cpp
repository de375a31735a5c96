// Based on: the paper's §3.2 "a collection of consecutive models is loaded"; PLY as described by
// Greg Turk, "The PLY Polygon File Format" (1994), the Stanford 3D Scanning Repository's format.
#include "io/read_ply.hpp"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "io/text_cursor.hpp"

namespace meshlog {
namespace {

enum class Scalar : uint8_t { i8, u8, i16, u16, i32, u32, i64, u64, f32, f64 };

size_t scalar_size(Scalar t) {
  switch (t) {
    case Scalar::i8:
    case Scalar::u8:
      return 1;
    case Scalar::i16:
    case Scalar::u16:
      return 2;
    case Scalar::i32:
    case Scalar::u32:
    case Scalar::f32:
      return 4;
    default:
      return 8;
  }
}

// Accepted spellings: the original names (char uchar short ushort int uint float double), the
// sized names of later writers (int8 uint8 int16 uint16 int32 uint32 float32 float64), and int64 /
// uint64, which some tools emit although the format never listed them.
std::optional<Scalar> parse_scalar(std::string_view s) {
  if (s == "char" || s == "int8") return Scalar::i8;
  if (s == "uchar" || s == "uint8") return Scalar::u8;
  if (s == "short" || s == "int16") return Scalar::i16;
  if (s == "ushort" || s == "uint16") return Scalar::u16;
  if (s == "int" || s == "int32") return Scalar::i32;
  if (s == "uint" || s == "uint32") return Scalar::u32;
  if (s == "int64") return Scalar::i64;
  if (s == "uint64") return Scalar::u64;
  if (s == "float" || s == "float32") return Scalar::f32;
  if (s == "double" || s == "float64") return Scalar::f64;
  return std::nullopt;
}

struct Property {
  std::string name;
  Scalar type = Scalar::f32;  // the item type for lists
  bool list = false;
  Scalar count_type = Scalar::u8;
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
  size_t line = 0;  // header line, for errors
};

enum class Encoding { ascii, little_endian, big_endian };

struct Header {
  Encoding encoding = Encoding::ascii;
  std::vector<Element> elements;
  size_t body = 0;       // byte offset of the first record
  size_t body_line = 0;  // line of the first record (ascii)
  std::string error;
};

Header parse_header(std::string_view bytes) {
  Header h;
  TextCursor in(bytes);
  auto fail = [&](std::string what) {
    h.error = fmt::format("ply: line {}: {}", in.line, what);
    return h;
  };
  if (in.word() != "ply" || !in.at_eol()) return fail("missing 'ply' magic line");
  bool have_format = false;
  for (in.next_line(); !in.at_end(); in.next_line()) {
    std::string_view keyword = in.word();
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      std::string_view encoding = in.word();
      if (encoding == "ascii") {
        h.encoding = Encoding::ascii;
      } else if (encoding == "binary_little_endian") {
        h.encoding = Encoding::little_endian;
      } else if (encoding == "binary_big_endian") {
        h.encoding = Encoding::big_endian;
      } else {
        return fail(fmt::format("unknown format '{}'", encoding.substr(0, 40)));
      }
      have_format = true;
    } else if (keyword == "element") {
      Element e;
      e.name = std::string(in.word());
      e.line = in.line;
      int64_t count;
      if (e.name.empty() || !in.integer(count) || count < 0) {
        return fail("element needs a name and a non-negative count");
      }
      e.count = static_cast<uint64_t>(count);
      h.elements.push_back(std::move(e));
    } else if (keyword == "property") {
      if (h.elements.empty()) return fail("property before any element");
      Property p;
      std::string_view type = in.word();
      if (type == "list") {
        p.list = true;
        std::string_view count_type = in.word();
        auto c = parse_scalar(count_type);
        if (!c) return fail(fmt::format("unknown list count type '{}'", count_type.substr(0, 40)));
        if (*c == Scalar::f32 || *c == Scalar::f64) return fail("list count type must be integral");
        p.count_type = *c;
        type = in.word();
      }
      auto t = parse_scalar(type);
      if (!t) return fail(fmt::format("unknown property type '{}'", type.substr(0, 40)));
      p.type = *t;
      p.name = std::string(in.word());
      if (p.name.empty()) return fail("property without a name");
      h.elements.back().properties.push_back(std::move(p));
    } else if (keyword == "end_header") {
      if (!have_format) return fail("end_header before any format line");
      in.next_line();
      h.body = in.offset_from(bytes.data());
      h.body_line = in.line;
      return h;
    } else {
      return fail(fmt::format("unknown header keyword '{}'", keyword.substr(0, 40)));
    }
  }
  return fail("header has no end_header");
}

template <typename T>
T load(const char* p, bool swap) {
  using U = std::conditional_t<
      sizeof(T) == 1, uint8_t,
      std::conditional_t<sizeof(T) == 2, uint16_t,
                         std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>>;
  U u;
  std::memcpy(&u, p, sizeof u);
  if (swap) {
    if constexpr (sizeof(U) == 2) u = __builtin_bswap16(u);
    if constexpr (sizeof(U) == 4) u = __builtin_bswap32(u);
    if constexpr (sizeof(U) == 8) u = __builtin_bswap64(u);
  }
  return std::bit_cast<T>(u);
}

double binary_value(const char* p, Scalar t, bool swap) {
  switch (t) {
    case Scalar::i8:
      return load<int8_t>(p, swap);
    case Scalar::u8:
      return load<uint8_t>(p, swap);
    case Scalar::i16:
      return load<int16_t>(p, swap);
    case Scalar::u16:
      return load<uint16_t>(p, swap);
    case Scalar::i32:
      return load<int32_t>(p, swap);
    case Scalar::u32:
      return load<uint32_t>(p, swap);
    case Scalar::i64:
      return static_cast<double>(load<int64_t>(p, swap));
    case Scalar::u64:
      return static_cast<double>(load<uint64_t>(p, swap));
    case Scalar::f32:
      return load<float>(p, swap);
    case Scalar::f64:
      return load<double>(p, swap);
  }
  return 0;
}

// Binary records are read straight from the bytes; every read checks what is left first.
struct BinaryReader {
  const char* begin;
  const char* p;
  const char* end;
  bool swap;

  size_t remaining() const { return static_cast<size_t>(end - p); }
  size_t mark() const { return static_cast<size_t>(p - begin); }
  std::string describe(size_t mark) const { return fmt::format("byte {}", mark); }

  bool value(Scalar t, double& out) {
    size_t n = scalar_size(t);
    if (remaining() < n) return false;
    out = binary_value(p, t, swap);
    p += n;
    return true;
  }
  bool skip(Scalar t, uint64_t n) {
    size_t size = scalar_size(t);
    if (n > remaining() / size) return false;
    p += n * size;
    return true;
  }
  // The fewest bytes one record can take: a list may be empty but its count is always there.
  static uint64_t min_record(const Element& e) {
    uint64_t bytes = 0;
    for (const Property& prop : e.properties) {
      bytes += scalar_size(prop.list ? prop.count_type : prop.type);
    }
    return bytes;
  }
  // Largest record count the bytes left could hold.
  uint64_t max_records(const Element& e) const {
    uint64_t min = min_record(e);
    return min == 0 ? std::numeric_limits<uint64_t>::max() : remaining() / min;
  }
  // Faces with at least three indices in `prop`, at most.
  uint64_t max_polygons(const Element& e, const Property& prop) const {
    return remaining() / (min_record(e) + 3 * scalar_size(prop.type));
  }
  // Elements without lists are skipped in one step.
  bool skip_fixed(const Element& e) {
    for (const Property& prop : e.properties) {
      if (prop.list) return false;
    }
    p += e.count * min_record(e);  // bounded by max_records, checked before
    return true;
  }
};

// Ascii records are whitespace-separated numbers; records usually sit one per line, but only the
// order of values matters.
struct AsciiReader {
  TextCursor in;
  const char* begin;

  size_t remaining() const { return static_cast<size_t>(in.end - in.p); }
  // The line of the next value, not of the separator before it.
  size_t mark() {
    in.skip_space();
    return in.line;
  }
  std::string describe(size_t mark) const { return fmt::format("line {}", mark); }

  bool value(Scalar, double& out) {
    in.skip_space();
    return in.number(out);
  }
  bool skip(Scalar, uint64_t n) {
    for (uint64_t i = 0; i < n; ++i) {
      in.skip_space();
      if (in.at_end()) return false;  // each word consumes a byte, so this loop is bounded
      in.word();
    }
    return true;
  }
  // Each value takes at least one character and one separator (the last may lack it).
  uint64_t max_records(const Element& e) const {
    uint64_t values = e.properties.size();
    return values == 0 ? std::numeric_limits<uint64_t>::max() : (remaining() + 1) / (2 * values);
  }
  // "3 0 0 0\n" is the shortest triangle.
  uint64_t max_polygons(const Element&, const Property&) const { return remaining() / 8 + 1; }
  bool skip_fixed(const Element& e) { return e.properties.empty(); }
};

bool as_count(double v, uint64_t limit, uint64_t& out) {
  if (!(v >= 0) || v != std::floor(v) || v >= static_cast<double>(limit)) return false;
  out = static_cast<uint64_t>(v);
  return true;
}

template <typename Reader>
std::string read_body(Reader& r, const Header& h, Mesh& mesh) {
  const Element* vertex = nullptr;
  const Element* face = nullptr;
  for (const Element& e : h.elements) {
    if (e.name == "vertex" && !vertex) vertex = &e;
    if (e.name == "face" && !face) face = &e;
  }
  if (!vertex) return "ply: no vertex element";
  if (vertex->count >= std::numeric_limits<uint32_t>::max()) {
    return fmt::format("ply: line {}: {} vertices is more than 32-bit indices can address",
                       vertex->line, vertex->count);
  }
  int xyz_at[3] = {-1, -1, -1};
  for (size_t j = 0; j < vertex->properties.size(); ++j) {
    const Property& prop = vertex->properties[j];
    int axis = prop.name == "x" ? 0 : prop.name == "y" ? 1 : prop.name == "z" ? 2 : -1;
    if (axis >= 0 && !prop.list && xyz_at[axis] < 0) xyz_at[axis] = static_cast<int>(j);
  }
  if (xyz_at[0] < 0 || xyz_at[1] < 0 || xyz_at[2] < 0) {
    return fmt::format("ply: line {}: vertex element lacks scalar x, y and z properties",
                       vertex->line);
  }
  int indices_at = -1;
  if (face) {
    for (size_t j = 0; j < face->properties.size(); ++j) {
      const Property& prop = face->properties[j];
      if (prop.list && (prop.name == "vertex_indices" || prop.name == "vertex_index")) {
        indices_at = static_cast<int>(j);
        break;
      }
    }
    if (indices_at < 0) {
      return fmt::format("ply: line {}: face element lacks a vertex_indices list", face->line);
    }
  }
  const uint64_t vertex_count = vertex->count;

  for (const Element& e : h.elements) {
    uint64_t max = r.max_records(e);
    if (e.count > max) {
      return fmt::format(
          "ply: line {}: element '{}' claims {} records but the {} bytes left hold at most {}",
          e.line, e.name.substr(0, 40), e.count, r.remaining(), max);
    }
    if (&e == vertex) {
      mesh.positions.reserve(e.count);
      for (uint64_t i = 0; i < e.count; ++i) {
        size_t at = r.mark();
        double xyz[3] = {0, 0, 0};
        for (size_t j = 0; j < e.properties.size(); ++j) {
          const Property& prop = e.properties[j];
          double v;
          if (prop.list) {
            uint64_t n;
            if (!r.value(prop.count_type, v) || !as_count(v, UINT64_MAX, n) ||
                !r.skip(prop.type, n)) {
              return fmt::format("ply: {}: bad or truncated vertex {}", r.describe(at), i);
            }
          } else if (static_cast<int>(j) == xyz_at[0] || static_cast<int>(j) == xyz_at[1] ||
                     static_cast<int>(j) == xyz_at[2]) {
            if (!r.value(prop.type, v)) {
              return fmt::format("ply: {}: bad or truncated vertex {}", r.describe(r.mark()), i);
            }
            xyz[j == static_cast<size_t>(xyz_at[0])   ? 0
                : j == static_cast<size_t>(xyz_at[1]) ? 1
                                                      : 2] = v;
          } else if (!r.skip(prop.type, 1)) {
            return fmt::format("ply: {}: truncated vertex {}", r.describe(r.mark()), i);
          }
        }
        if (!all_finite(xyz[0], xyz[1], xyz[2])) {
          return fmt::format("ply: {}: vertex {} has a non-finite coordinate", r.describe(at), i);
        }
        mesh.positions.emplace_back(xyz[0], xyz[1], xyz[2]);
      }
    } else if (&e == face) {
      const Property& indices = e.properties[static_cast<size_t>(indices_at)];
      mesh.triangles.reserve(std::min<uint64_t>(e.count, r.max_polygons(e, indices)));
      for (uint64_t i = 0; i < e.count; ++i) {
        for (size_t j = 0; j < e.properties.size(); ++j) {
          const Property& prop = e.properties[j];
          size_t at = r.mark();
          double v;
          if (!prop.list) {
            if (!r.skip(prop.type, 1)) {
              return fmt::format("ply: {}: truncated face {}", r.describe(at), i);
            }
            continue;
          }
          uint64_t n;
          if (!r.value(prop.count_type, v) || !as_count(v, UINT64_MAX, n)) {
            return fmt::format("ply: {}: bad or truncated list count in face {}", r.describe(at),
                               i);
          }
          if (static_cast<int>(j) != indices_at) {
            if (!r.skip(prop.type, n)) {
              return fmt::format("ply: {}: truncated face {}", r.describe(at), i);
            }
            continue;
          }
          if (n < 3)
            return fmt::format("ply: {}: face {} has {} vertices, needs 3", r.describe(at), i, n);
          uint32_t first = 0, previous = 0;
          for (uint64_t k = 0; k < n; ++k) {
            uint64_t index;
            if (!r.value(prop.type, v)) {
              return fmt::format("ply: {}: bad or truncated index in face {}", r.describe(r.mark()),
                                 i);
            }
            if (!as_count(v, vertex_count, index)) {
              return fmt::format("ply: {}: face {} index {} out of range ({} vertices)",
                                 r.describe(at), i, v, vertex_count);
            }
            uint32_t idx = static_cast<uint32_t>(index);
            if (k == 0) first = idx;
            if (k >= 2) mesh.triangles.push_back({first, previous, idx});
            previous = idx;
          }
        }
      }
    } else if (!r.skip_fixed(e)) {
      for (uint64_t i = 0; i < e.count; ++i) {
        for (const Property& prop : e.properties) {
          size_t at = r.mark();
          double v;
          uint64_t n = 1;
          if (prop.list && (!r.value(prop.count_type, v) || !as_count(v, UINT64_MAX, n))) {
            return fmt::format("ply: {}: bad list count in element '{}'", r.describe(at),
                               e.name.substr(0, 40));
          }
          if (!r.skip(prop.type, n)) {
            return fmt::format("ply: {}: truncated element '{}'", r.describe(at),
                               e.name.substr(0, 40));
          }
        }
      }
    }
  }
  return {};
}

}  // namespace

LoadResult read_ply(std::string_view bytes) {
  LoadResult result;
  result.mesh.format = "ply";
  Header h = parse_header(bytes);
  if (!h.error.empty()) {
    result.error = std::move(h.error);
    return result;
  }
  std::string_view body = bytes.substr(h.body);
  if (h.encoding == Encoding::ascii) {
    AsciiReader r{TextCursor(body), body.data()};
    r.in.line = h.body_line;
    result.error = read_body(r, h, result.mesh);
  } else {
    bool big = h.encoding == Encoding::big_endian;
    BinaryReader r{bytes.data(), body.data(), body.data() + body.size(),
                   big != (std::endian::native == std::endian::big)};
    result.error = read_body(r, h, result.mesh);
  }
  if (!result.ok()) {
    result.mesh = Mesh{};
    result.mesh.format = "ply";
  }
  return result;
}

}  // namespace meshlog
