// Keyframe: one model version split into parts (connected components), each described by the
// paper's area-weighted PCA box (§4.1), with the part hierarchy and self-similarity groups.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "io/mesh.hpp"

namespace meshlog {

struct Component {
  uint32_t polygons = 0;  // non-degenerate triangles
  double area = 0;
  Vec3 centroid = Vec3::Zero();              // area-weighted vertex centroid (the paper's v̄)
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns: unit axes of w, h, d
  Vec3 extents = Vec3::Zero();               // box side lengths w >= h >= d along `axes`
  Vec3 box_center = Vec3::Zero();            // centre of the PCA box, global coordinates
  double volume = 0;                         // w * h * d
  int32_t parent = -1;                       // index of the parent component, -1 for a root
  uint32_t group = 0;                        // self-similarity group, an index within the frame
  int32_t name = -1;                         // index into Keyframe::names, -1 when unnamed
  Vec3 bounds_min = Vec3::Zero();            // the axis-aligned box a user sees, in the file's
  Vec3 bounds_max = Vec3::Zero();            // own axes
  uint64_t hash = 0;  // of the surface as a set of triangles, in any order (0: no surface kept)
};

// The surface of one part: its welded points and its non-degenerate triangles, indices local to
// the part. Empty for keyframes built from descriptors alone (tests).
struct PartSurface {
  std::span<const Vec3> positions;
  std::span<const std::array<uint32_t, 3>> triangles;
  uint64_t content = 0;  // SurfaceData::content, 0 when unknown
  bool empty() const { return triangles.empty(); }
};

// The welded points and triangles of one part, owned apart from any keyframe: versions where a
// part is the same bytes share one (SurfacePool), so a history's memory grows with what changed,
// not with its length times the model. The arrays are the surface's own, or lie in memory an
// owner keeps alive: a keyframe record read back from the cache, used where it lies
// (keyframe_wire), not copied.
class SurfaceData {
 public:
  using Triangle = std::array<uint32_t, 3>;

  SurfaceData() = default;
  SurfaceData(std::vector<Vec3> positions, std::vector<Triangle> triangles) {
    auto own = std::make_shared<const Arrays>(Arrays{std::move(positions), std::move(triangles)});
    positions_ = own->positions;
    triangles_ = own->triangles;
    owner_ = std::move(own);
  }
  // Arrays in memory that `owner` keeps alive and nothing changes.
  SurfaceData(std::shared_ptr<const void> owner, std::span<const Vec3> positions,
              std::span<const Triangle> triangles)
      : owner_(std::move(owner)), positions_(positions), triangles_(triangles) {}

  std::span<const Vec3> positions() const { return positions_; }
  std::span<const Triangle> triangles() const { return triangles_; }
  size_t bytes() const { return positions_.size_bytes() + triangles_.size_bytes(); }

  uint64_t content = 0;  // hash of the bytes of both, set by SurfacePool; 0: not hashed

 private:
  struct Arrays {
    std::vector<Vec3> positions;
    std::vector<Triangle> triangles;
  };
  std::shared_ptr<const void> owner_;  // of the arrays: an Arrays, or what holds a record
  std::span<const Vec3> positions_;
  std::span<const Triangle> triangles_;
};

// Triangle t of a surface as its 9 coordinates from its lexicographically smallest corner on,
// in its own winding order: the same for the same triangle whatever corner a file starts with.
std::array<double, 9> canonical_triangle(const PartSurface& surface, size_t t);

struct Keyframe {
  std::vector<Component> components;  // ordered by first triangle in the file
  std::vector<std::string> names;     // source part names (copied from the Mesh)
  uint64_t polygons = 0;              // non-degenerate triangles over all components
  uint32_t groups = 0;                // number of self-similarity groups
  Vec3 bbox_min = Vec3::Zero();
  Vec3 bbox_max = Vec3::Zero();
  double scale = 0;                   // bbox diagonal; every tolerance is relative to it
  // Every length above and below is the file's length × 2^-unit_exponent (areas × 2^-2e, volumes
  // × 2^-3e), so that the analysis runs on numbers near 1 at any scale (unit_exponent.hpp).
  int unit_exponent = 0;

  // The surfaces of the parts, for comparing matched pairs (compare_parts): surfaces[c] is part
  // c's, never null when present, and shared with other keyframes where the part is the same
  // bytes. Empty when the keyframe was built from descriptors alone.
  std::vector<std::shared_ptr<const SurfaceData>> surfaces;
  uint64_t geometry_hash = 0;  // of all parts' surfaces, independent of their order in the file

  PartSurface surface(uint32_t c) const {
    if (c >= surfaces.size()) return {};
    return {surfaces[c]->positions(), surfaces[c]->triangles(), surfaces[c]->content};
  }

  // Part c's name from the file, or null when it has none.
  const std::string* name_of(uint32_t c) const {
    const int64_t name = components[c].name;
    return name >= 0 && size_t(name) < names.size() ? &names[size_t(name)] : nullptr;
  }
};

}  // namespace meshlog
