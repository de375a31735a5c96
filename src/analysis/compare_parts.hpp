// compare_parts: how a matched pair of parts differs (issue 7): the rigid motion that maps the old
// version onto the new one, whether the surface is otherwise the same, the boxes a user can
// check, and where the surface changed.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "analysis/keyframe.hpp"
#include "analysis/timeline.hpp"

namespace meshlog {

// x -> rotation * x + translation.
struct RigidMotion {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 translation = Vec3::Zero();
  Vec3 apply(const Vec3& x) const { return rotation * x + translation; }
};

struct PartComparison {
  bool identical = false;    // the same triangles (in any order): nothing else was computed
  RigidMotion motion;        // old -> new; identity when below tolerance
  Vec3 centre = Vec3::Zero();       // the old part's centroid: the turn is about it
  Vec3 translation = Vec3::Zero();  // how far the centre moved (zero below tolerance)
  Vec3 axis = Vec3::UnitZ();        // of the turn, unit, right-handed
  double degrees = 0;               // of the turn about `axis`, in [0, 180]; 0 below tolerance
  // Symmetric surface distance after the motion: the largest sampled one with
  // CompareOptions::exact_distance (or the same triangulation); otherwise 0 for the same shape
  // and, for a changed one, the first found beyond the tolerance (a lower bound of the largest).
  double distance = 0;
  bool same_shape = true;    // distance <= tolerance
  Vec3 size_before = Vec3::Zero();  // axis-aligned extents of the old part turned by the motion
  Vec3 size_after = Vec3::Zero();   // axis-aligned extents of the new part, the model's axes
  std::vector<Region> regions;      // when !same_shape: the changed surface, largest first
};

struct CompareOptions {
  double tolerance = 0;  // absolute length; surfaces closer than this are the same
  bool regions = true;   // group the changed surface into regions (costs a pass over all faces)
  // Measure PartComparison::distance whole when the shape changed (`check` prints it); the
  // verdict alone stops at the first point beyond the tolerance.
  bool exact_distance = false;
  // Only the motion, found quickly (fit_model_transform's candidates): the best of the identity,
  // the centroid shift and the PCA frame candidates on a few samples, refined by one short ICP;
  // no verdict (same_shape false, distance infinite), no sizes, no regions.
  bool motion_only = false;
};

// before/after: the two versions' surfaces and descriptors (the same part, matched by
// correspond). `model`: when the whole model was transformed (model_transformed), the old part
// is mapped through it first, so only the part's own change is left; identity otherwise.
// Parts without a kept surface (keyframes built from descriptors) are compared by their
// descriptors: the centroid's move, the PCA extents, no turn, no regions.
// Registration: candidate motions are the identity, the centroid shift, the vertex-to-vertex fit
// when both versions share their triangulation (exact for a rigid copy: then nothing else is
// searched), and the 24 axis permutations and sign flips that map one PCA frame onto the other;
// the promising ones are refined by trimmed point-to-plane ICP on area-weighted samples, and the
// one that lays the most surface within reach of the other wins, ties going to the smaller
// motion (a symmetric part turned onto itself did not turn). See compare_parts.cpp for the rules.
// Cost: bounded samples per part (a few hundred for the fit, up to 4096 vertices for the verdict)
// with closest-point queries on a triangle tree; regions visit every face once.
PartComparison compare_parts(const PartSurface& before, const Component& old_part,
                             const PartSurface& after, const Component& new_part,
                             const CompareOptions& options, const Similarity& model = {});

// Sets out.motion, and from it and out.centre the move, the turn's axis and degrees as
// PartComparison gives them (a turn above 180° as its complement about the opposite axis; at
// exactly 180°, the axis whose first non-zero component is positive).
void describe_motion(PartComparison& out, const RigidMotion& motion);

// The tolerance of the shape verdict for a model of size `scale` (bbox diagonal): `relative` of
// the size, but never below the noise floor where float storage and exporters' rounding live
// (1e-3 in file units, i.e. coordinates rounded to three decimals, capped at 1% of the size so a
// tiny model keeps a meaningful tolerance).
double shape_tolerance(double scale, double relative);

}  // namespace meshlog
