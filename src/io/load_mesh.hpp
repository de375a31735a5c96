// load_mesh: bytes of one model file -> Mesh, or a message that says what is wrong and where.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "io/mesh.hpp"

namespace meshlog {

// Reads a file that the model refers to (`.gltf` -> `.bin`, `.obj` -> `.mtl`), by a path relative
// to the model's own directory. Returns nothing when it does not exist or lies outside the tree.
using SiblingReader = std::function<std::optional<std::string>(std::string_view relative_path)>;

struct LoadResult {
  Mesh mesh;
  std::string error;  // empty on success; otherwise one line, naming the line or byte offset
  bool ok() const { return error.empty(); }
};

// Loads a model from memory. `name` is the file name (its extension picks the reader; the content
// is sniffed where the extension is missing or ambiguous). STL, OBJ, PLY and OFF use native
// readers; every other format goes through Assimp with node transforms applied. Never throws for
// bad input; never allocates more than the bytes present justify.
LoadResult load_mesh(std::string_view bytes, std::string_view name,
                     const SiblingReader& read_sibling = {});

}  // namespace meshlog
