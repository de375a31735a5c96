// Keyframe: one model version split into parts (connected components), each described by the
// paper's area-weighted PCA box (§4.1), with the part hierarchy and self-similarity groups.
#pragma once

#include <Eigen/Core>
#include <cstdint>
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
};

struct Keyframe {
  std::vector<Component> components;  // ordered by first triangle in the file
  std::vector<std::string> names;     // source part names (copied from the Mesh)
  uint64_t polygons = 0;              // non-degenerate triangles over all components
  uint32_t groups = 0;                // number of self-similarity groups
  Vec3 bbox_min = Vec3::Zero();
  Vec3 bbox_max = Vec3::Zero();
  double scale = 0;                   // bbox diagonal; every tolerance is relative to it
};

}  // namespace meshlog
