// The triangle mesh every loader produces and the analysis consumes.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace meshlog {

using Vec3 = Eigen::Vector3d;

// A triangle mesh as read from one file, in the file's own units and coordinates (node transforms
// already applied for scene formats).
//   positions: #V points, all finite.
//   triangles: #F index triples, each index < #V (degenerate triangles are kept; the analysis
//              ignores them).
//   triangle_names: empty, or #F indices into `names`: the source part a triangle came from
//              (OBJ `o`/`g`, a scene node or mesh name).
struct Mesh {
  std::vector<Vec3> positions;
  std::vector<std::array<uint32_t, 3>> triangles;
  std::vector<uint32_t> triangle_names;
  std::vector<std::string> names;
  std::string format;  // "stl", "obj", "ply", "off", or the Assimp importer's extension
};

}  // namespace meshlog
