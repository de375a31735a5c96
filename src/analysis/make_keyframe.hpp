// make_keyframe: Mesh -> Keyframe. Welds exactly-equal positions, splits the mesh into connected
// components, describes each by its PCA box, links the part hierarchy and the self-similarity
// groups (§4, §4.1).
#pragma once

#include "analysis/keyframe.hpp"
#include "analysis/options.hpp"
#include "io/mesh.hpp"

namespace meshlog {

Keyframe make_keyframe(const Mesh& mesh, const AnalysisOptions& options = {});

}  // namespace meshlog
