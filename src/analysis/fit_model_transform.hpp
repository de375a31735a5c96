// fit_model_transform: whether most matched parts of two frames share one similarity transform —
// the whole model turned over for printing, scaled, or shifted (issue 7, item 5).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <utility>

#include "analysis/keyframe.hpp"
#include "analysis/timeline.hpp"

namespace meshlog {

// before, after: two keyframes; pairs: (component of `before`, component of `after`) of the
// parts correspond matched between them, each index in range.
// tolerance: absolute length (shape_tolerance of the model).
// Candidates come from the largest parts (up to 16): each part's own registration, with the
// scale its area change implies, gives one transform; an old part (up to 512 of them, evenly
// sampled) is an inlier of a transform when the transform maps its centroid and its PCA extents
// onto those of some new part (within 10 × tolerance, and 1e-3 of the model size) — any part, not
// only its pair, so a poor rotation-blind matching does not hide the transform. The transform with
// most inliers wins (ties: more inlier area), its scale and translation refitted by least squares
// over the inliers with its rotation kept. Returns it when it has at least two inliers, more than
// half of the sampled parts of the larger frame, and moves some corner of the old
// model's box by more than the tolerance; nothing otherwise (also when at least half of the pairs
// did not change at all, or model_in_place: the normal case, decided before any registration).
// A candidate's transform counts only when it lays its own pair onto each other (centroids within
// that reach), and a candidate is not registered at all when no such transform could have more
// than half the inliers: a similarity keeps distances times its scale, so the old parts' distances
// from the pair's old part bound which new parts they can land on (parts all reshaped in place,
// as the wine rack's halved bottles, cost no registration).
// Whether at least half of the old parts (sampled as above) lie on a new part of their shape
// without any transform: the model did not move as a whole. O(n log n).
bool model_in_place(const Keyframe& before, const Keyframe& after, double tolerance);

std::optional<Similarity> fit_model_transform(const Keyframe& before, const Keyframe& after,
                                              std::span<const std::pair<uint32_t, uint32_t>> pairs,
                                              double tolerance);

}  // namespace meshlog
