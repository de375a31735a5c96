// changed_regions: the changed faces of one part's surface grouped into connected regions over
// face adjacency (issue 7, item 4), so a log line can say where a single body changed.
#pragma once

#include <cstdint>
#include <vector>

#include "analysis/keyframe.hpp"

namespace meshlog {

struct FaceRegion {
  std::vector<uint32_t> faces;  // ascending indices into the surface's triangles
};

// surface: one part (positions, triangles with local indices).
// changed: #F flags, the faces that changed.
// Two changed faces are in one region when they share an edge (OpenMesh's half-edge adjacency);
// faces OpenMesh cannot take into a manifold mesh (a third face on an edge, a flipped neighbour)
// join the regions of the changed faces they share a vertex with. Regions are returned largest
// face count first. O(#V + #F).
std::vector<FaceRegion> changed_regions(const PartSurface& surface,
                                        const std::vector<uint8_t>& changed);

}  // namespace meshlog
