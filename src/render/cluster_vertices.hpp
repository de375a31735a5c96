// cluster_vertices: a coarser copy of a surface for display, by vertex clustering — the points
// that fall into one cell of a regular grid become their average, and the triangles left with
// fewer than three distinct corners are dropped.
// Based on: Rossignac and Borrel, "Multi-resolution 3D approximations for rendering complex
// scenes" (1993), uniform clustering.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "io/mesh.hpp"

namespace meshlog {

struct ClusteredSurface {
  std::vector<Vec3> positions;
  std::vector<std::array<uint32_t, 3>> triangles;  // indices into positions
};

// positions: the surface's points; triangles: indices into positions (each < positions.size()).
// cells: grid cells along the longest side of the surface's box (>= 1); the other sides get
// cells of the same size. Triangles that keep three distinct cells are kept once each.
ClusteredSurface cluster_vertices(std::span<const Vec3> positions,
                                  std::span<const std::array<uint32_t, 3>> triangles,
                                  uint32_t cells);

// The finest clustering of the surface with at most `budget` triangles: cluster_vertices over
// coarser and coarser grids, from 1024 cells down. A surface already within budget is copied.
ClusteredSurface decimate_to(std::span<const Vec3> positions,
                             std::span<const std::array<uint32_t, 3>> triangles, size_t budget);

}  // namespace meshlog
