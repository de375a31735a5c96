// Based on: the paper's §3.2 "a collection of consecutive models is loaded": one entry point
// that turns the bytes of any keyframe file into the Mesh the pre-processing (§4) consumes.
#include "io/load_mesh.hpp"

#include <fmt/format.h>

#include "io/read_assimp.hpp"
#include "io/read_assimp_guarded.hpp"
#include "io/read_obj.hpp"
#include "io/read_off.hpp"
#include "io/read_ply.hpp"
#include "io/read_stl.hpp"
#include "io/text_cursor.hpp"
#include "util/format_bytes.hpp"
#include "util/mapped_file.hpp"

namespace meshlog {
namespace {

using NativeReader = LoadResult (*)(std::string_view);

// The extension after the last '.' of the last path segment, lowercased; empty when there is
// none or it holds characters no model extension has (then it cannot be a useful hint).
std::string extension_of(std::string_view name) {
  size_t slash = name.find_last_of("/\\");
  if (slash != std::string_view::npos) name.remove_prefix(slash + 1);
  size_t dot = name.rfind('.');
  if (dot == std::string_view::npos || dot == 0) return {};
  std::string ext(name.substr(dot + 1));
  if (ext.size() > 16) return {};
  for (char& c : ext) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return {};
  }
  return ext;
}

NativeReader native_for_extension(std::string_view ext) {
  if (ext == "stl") return read_stl;
  if (ext == "obj") return read_obj;
  if (ext == "ply") return read_ply;
  if (ext == "off") return read_off;
  return nullptr;
}

// Recognises native formats by content, for files whose extension says nothing useful. Only
// signatures that other formats do not share are trusted; OBJ has none, so its first statement
// must be one only OBJ uses.
NativeReader native_for_content(std::string_view bytes) {
  if (bytes.starts_with("ply\n") || bytes.starts_with("ply\r\n")) return read_ply;
  if (bytes.size() >= 84) {
    uint64_t count = static_cast<uint8_t>(bytes[80]) | static_cast<uint8_t>(bytes[81]) << 8 |
                     static_cast<uint8_t>(bytes[82]) << 16 |
                     static_cast<uint64_t>(static_cast<uint8_t>(bytes[83])) << 24;
    if (84 + 50 * count == bytes.size()) return read_stl;
  }
  TextCursor in(bytes);
  in.skip_space('#');
  std::string_view first = in.word();
  if (first == "OFF" || first == "COFF" || first == "NOFF" || first == "CNOFF" ||
      first == "STOFF" || first == "STNOFF" || first == "STCOFF" || first == "STCNOFF") {
    return read_off;
  }
  if (equals_nocase(first, "solid")) return read_stl;
  if (first == "v" || first == "vn" || first == "vt" || first == "mtllib" || first == "usemtl" ||
      first == "o" || first == "g" || first == "f") {
    return read_obj;
  }
  return nullptr;
}

std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

}  // namespace

ReadLimits read_limits_for_max_size(uint64_t max_size) {
  ReadLimits limits;
  limits.max_bytes = max_size;
  if (max_size > ReadLimits::kDefaultMaxBytes) {
    double grow = double(max_size) / double(ReadLimits::kDefaultMaxBytes);
    limits.max_triangles = uint64_t(double(limits.max_triangles) * grow);
    limits.importer_memory = uint64_t(double(limits.importer_memory) * grow);
  }
  return limits;
}

std::string size_limit_error(uint64_t size, const ReadLimits& limits) {
  if (size <= limits.max_bytes) return {};
  return fmt::format(
      "{} ({} bytes) is over the size limit of {}; raise it with `git config meshlog.maxSize {}`",
      format_bytes(size), size, format_bytes(limits.max_bytes),
      fmt::format("{}m", (size >> 20) + 1));
}

LoadResult load_mesh(std::string_view bytes, std::string_view name,
                     const SiblingReader& read_sibling, const ReadLimits& limits) {
  std::string ext = extension_of(name);
  NativeReader native = native_for_extension(ext);
  std::string label = ext.empty() ? "model" : ext;
  LoadResult result;
  if (bytes.empty()) {
    result.error = label + ": empty file";
    return result;
  }
  // A blob that is an LFS pointer would otherwise parse as an OBJ with no faces, or as garbage.
  if (bytes.starts_with("version https://git-lfs.github.com/spec/v1")) {
    result.error = label + ": git-lfs pointer, not the model: run `git lfs pull`";
    return result;
  }
  if (std::string why = size_limit_error(bytes.size(), limits); !why.empty()) {
    result.error = label + ": " + why;
    return result;
  }
  if (!native && !assimp_knows_extension(ext)) native = native_for_content(bytes);
  result = native ? native(bytes) : read_assimp_guarded(bytes, ext, read_sibling, limits);
  if (result.ok() && result.mesh.triangles.empty()) {
    result.error = result.mesh.format + ": no triangles";
  }
  if (result.ok() && result.mesh.triangles.size() > limits.max_triangles) {
    result.error = fmt::format(
        "{}: {} triangles is over the budget of {} triangles; raise it with `git config "
        "meshlog.maxSize` (the budget grows with the size limit)",
        result.mesh.format, result.mesh.triangles.size(), limits.max_triangles);
  }
  if (!result.ok()) {
    result.error = one_line(std::move(result.error));
    std::string format = std::move(result.mesh.format);
    result.mesh = Mesh{};
    result.mesh.format = std::move(format);
  }
  return result;
}

LoadResult load_mesh_from(const Bytes& bytes, std::string_view name,
                          const SiblingReader& read_sibling, const ReadLimits& limits) {
  LoadResult loaded = load_mesh(bytes, name, read_sibling, limits);
  if (std::string why = damage_error(bytes); !why.empty()) {
    loaded = LoadResult{};
    loaded.error = std::move(why);
  }
  return loaded;
}

}  // namespace meshlog
