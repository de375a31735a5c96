// read_assimp: any format Assimp imports -> Mesh, node transforms applied, from memory only.
#pragma once

#include <string_view>

#include "io/load_mesh.hpp"

namespace meshlog {

// Reads a model held in memory with Assimp (post-processing: aiProcess_Triangulate only; the
// analysis welds vertices itself, so JoinIdenticalVertices would only cost time).
//   bytes: the whole file.
//   hint: its extension without the dot, any case ("gltf", "fbx"); empty lets Assimp sniff.
//   read_sibling: serves files the model refers to (".gltf" -> ".bin", ".obj" -> ".mtl") by a
//                 relative path; absolute paths, URLs and ".." escapes are refused before it is
//                 called. May be empty: then no sibling exists.
// Returns one copy of a mesh per node that draws it, transformed by the node's accumulated
// transform, so instances land where they are drawn. triangle_names come from node names (the
// mesh name where the node has none); names deduplicated. Point and line primitives are dropped.
// Never prints (no Assimp logger is attached) and never throws. Errors read "<hint>: <Assimp's
// message>" on one line. Mesh::format is the lowercase hint, or "assimp" without one.
LoadResult read_assimp(std::string_view bytes, std::string_view hint,
                       const SiblingReader& read_sibling = {});

// True when Assimp has an importer registered for this extension (without the dot, any case).
bool assimp_knows_extension(std::string_view extension);

}  // namespace meshlog
