// load_mesh: bytes of one model file -> Mesh, or a message that says what is wrong and where.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "io/mesh.hpp"
#include "util/bytes.hpp"

namespace meshlog {

// Reads a file that the model refers to (`.gltf` -> `.bin`, `.obj` -> `.mtl`), by a path relative
// to the model's own directory. Returns nothing when it does not exist or lies outside the tree.
using SiblingReader = std::function<std::optional<std::string>(std::string_view relative_path)>;

// What one file may cost. Every reader refuses a file over max_bytes and a model over
// max_triangles; an Assimp import runs in a child process that may add importer_memory of address
// space and use importer_cpu_seconds of CPU (and is killed after importer_wall_seconds).
struct ReadLimits {
  static constexpr uint64_t kDefaultMaxBytes = uint64_t{512} << 20;
  static constexpr uint64_t kDefaultMaxTriangles = uint64_t{1} << 25;
  uint64_t max_bytes = kDefaultMaxBytes;
  uint64_t max_triangles = kDefaultMaxTriangles;
  uint64_t importer_memory = uint64_t{2} << 30;
  unsigned importer_cpu_seconds = 60;
  unsigned importer_wall_seconds = 180;
};

// The limits for `git config meshlog.maxSize <bytes>`: the size limit itself, and the triangle
// budget and importer memory grown in proportion (never below the defaults).
ReadLimits read_limits_for_max_size(uint64_t max_size);

// The one-line reason when `size` bytes exceed limits.max_bytes, naming meshlog.maxSize; empty
// when they do not.
std::string size_limit_error(uint64_t size, const ReadLimits& limits);

struct LoadResult {
  Mesh mesh;
  std::string error;    // empty on success; otherwise one line, naming the line or byte offset
  std::string warning;  // on success, what was tolerated (an STL's padding), one line; or empty
  bool ok() const { return error.empty(); }
};

// Loads a model from memory. `name` is the file name (its extension picks the reader; the content
// is sniffed where the extension is missing or ambiguous). STL, OBJ, PLY and OFF use native
// readers; every other format goes through Assimp, guarded in a child process
// (read_assimp_guarded), with node transforms applied. `limits` bounds the bytes and triangles of
// every reader. Never throws for bad input; never allocates more than the bytes present justify.
LoadResult load_mesh(std::string_view bytes, std::string_view name,
                     const SiblingReader& read_sibling = {}, const ReadLimits& limits = {});

// load_mesh over bytes a reader gave: when some were lost while they were parsed
// (Bytes::damaged, a mapped file that got shorter), the error that says so instead of what the
// zeros in their place parsed to.
LoadResult load_mesh_from(const Bytes& bytes, std::string_view name,
                          const SiblingReader& read_sibling, const ReadLimits& limits);

}  // namespace meshlog
