// make_keyframe: Mesh -> Keyframe. Welds exactly-equal positions, splits the mesh into connected
// components, describes each by its PCA box, links the part hierarchy and the self-similarity
// groups (§4, §4.1).
#pragma once

#include "analysis/keyframe.hpp"
#include "analysis/options.hpp"
#include "analysis/surface_pool.hpp"
#include "io/mesh.hpp"

namespace meshlog {

// With a pool, part surfaces equal to ones already there are shared with them.
Keyframe make_keyframe(const Mesh& mesh, const AnalysisOptions& options = {},
                       SurfacePool* pool = nullptr);

}  // namespace meshlog
