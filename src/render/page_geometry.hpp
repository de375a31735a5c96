// page_geometry: the parts of every analysed version as the HTML page draws them — each distinct
// surface once (same Component::hash, same surface), its positions quantized to 16 bits in its
// own box, and a coarser display copy (cluster_vertices) when the distinct surfaces together
// pass a triangle budget.
#pragma once

#include <cstdint>
#include <vector>

#include "history/report.hpp"
#include "io/mesh.hpp"

namespace meshlog {

struct PageSurface {
  Vec3 min = Vec3::Zero();   // the box the positions are quantized in, in the keyframes' unit
  Vec3 size = Vec3::Zero();  // (Keyframe::unit_exponent); a side of 0 stores 0
  std::vector<uint16_t> positions;  // x, y, z per point: 0 at min, 65535 at min + size
  std::vector<uint32_t> triangles;  // three point indices per triangle
  uint64_t source_triangles = 0;    // before decimation
};

struct PageGeometry {
  std::vector<PageSurface> surfaces;
  std::vector<std::vector<uint32_t>> parts;  // [keyframe][component]: index into surfaces
  uint64_t source_triangles = 0;             // of the distinct surfaces, before decimation
  uint64_t triangles = 0;                    // of the distinct surfaces as stored
  bool decimated = false;                    // the budget was passed: the stored copy is coarser
};

// report: analysed (keyframes share one unit). triangle_budget: the most triangles stored over
// all distinct surfaces; past it every surface is decimated in the same proportion.
PageGeometry page_geometry(const Report& report, uint64_t triangle_budget);

}  // namespace meshlog
