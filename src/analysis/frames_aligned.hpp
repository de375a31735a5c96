// frames_aligned: whether two keyframes share one coordinate system (the normal case of a file
// edited in place), so that correspond may compare absolute positions and tell mirror-symmetric
// twins apart, instead of the paper's rotation-blind distances to the parent (§4.1, eq. 3).
#pragma once

#include "analysis/keyframe.hpp"
#include "analysis/options.hpp"

namespace meshlog {

// a, b: two keyframes (any sizes, either may be empty). Parts whose box extents are nearly
// identical across the frames (within options.size_tolerance × the part's own box diagonal) are
// the evidence: the frames are aligned when at least two thirds of those parts sit at the same
// place (absolute centroids within 10 × size_tolerance × the larger frame scale). Parts whose shape
// is unique in both frames are used when there are any, since a twin can stand in for another twin
// at a different place; otherwise every part with a same-shaped counterpart votes. No evidence at
// all (nothing kept its shape) counts as aligned, the normal case for a file edited in place. Cost:
// O(n log n) in the number of parts.
bool frames_aligned(const Keyframe& a, const Keyframe& b, const AnalysisOptions& options = {});

}  // namespace meshlog
