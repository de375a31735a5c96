// Based on: Doboš, Mitra, Steed 2014, "3D Timeline", §4 (no global alignment is assumed) and
// §4.1; the test itself is ours: the paper always uses the alignment-free eq. 3.
#include "analysis/frames_aligned.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "analysis/descriptor_errors.hpp"
#include "util/kd_tree.hpp"

namespace meshlog {

namespace {

// Parts looked at within the place tolerance of a part: enough unless thousands of parts crowd
// into 1% of the model.
constexpr uint32_t kHitLimit = 32;

KdTree extents_tree(const Keyframe& frame) {
  std::vector<double> coordinates;
  coordinates.reserve(frame.components.size() * 3);
  for (const Component& c : frame.components) {
    coordinates.insert(coordinates.end(), {c.extents.x(), c.extents.y(), c.extents.z()});
  }
  return KdTree(std::move(coordinates), 3);
}

double safe_scale(double scale) {
  return std::isfinite(scale) && scale > 0 ? scale : 0;
}

}  // namespace

bool frames_aligned(const Keyframe& a, const Keyframe& b, const AnalysisOptions& options) {
  if (a.components.empty() || b.components.empty()) return true;
  const double scale = std::max(safe_scale(a.scale), safe_scale(b.scale));
  const double relative = std::isfinite(options.size_tolerance) && options.size_tolerance >= 0
                              ? options.size_tolerance
                              : AnalysisOptions{}.size_tolerance;
  // "Same shape" is near-identical boxes: extents within size_tolerance of the part's own box
  // diagonal. Relative to the part, not the model, so a model of thousands of small parts with
  // similar sizes does not pair unrelated parts by coincidence (unchanged parts have identical
  // boxes, so strictness costs nothing). "Same place" is 1% of the model scale (ten times
  // size_tolerance): moving a whole model (a rotation, a new origin) displaces parts by a fair
  // fraction of its size, an untouched part in a file edited in place does not move at all, and
  // a whole model nudged by less than 1% is still matched well by absolute positions.
  const double place_tolerance = 10 * relative * scale;
  const KdTree tree_a = extents_tree(a);
  const KdTree tree_b = extents_tree(b);
  std::vector<double> positions;
  positions.reserve(b.components.size() * 3);
  for (const Component& c : b.components) {
    positions.insert(positions.end(), {c.centroid.x(), c.centroid.y(), c.centroid.z()});
  }
  const KdTree places_b(std::move(positions), 3);

  uint32_t unique_total = 0, unique_agree = 0, any_total = 0, any_agree = 0;
  for (const Component& c : a.components) {
    const double e[3] = {c.extents.x(), c.extents.y(), c.extents.z()};
    const double tolerance = relative * c.extents.norm();
    const std::vector<Neighbor> shapes = tree_b.within(e, tolerance, 2);
    if (shapes.empty()) continue;
    // Same place, same shape: searched by place, since a pile of thousands of twins would
    // drown the one at the same place in a search by shape.
    const double v[3] = {c.centroid.x(), c.centroid.y(), c.centroid.z()};
    bool same_place = false;
    for (const Neighbor& hit : places_b.within(v, place_tolerance, kHitLimit)) {
      if (shape_error(b.components[hit.index], c) <= tolerance) same_place = true;
    }
    ++any_total;
    any_agree += same_place;
    // Unique on both sides: no other part within twice the tolerance in its own frame, so this
    // pairing cannot be a twin standing in for another.
    if (shapes.size() != 1) continue;
    if (tree_a.within(e, 2 * tolerance, 2).size() != 1) continue;
    const Component& other = b.components[shapes[0].index];
    const double f[3] = {other.extents.x(), other.extents.y(), other.extents.z()};
    if (tree_b.within(f, 2 * tolerance, 2).size() != 1) continue;
    ++unique_total;
    unique_agree += (other.centroid - c.centroid).norm() <= place_tolerance;
  }
  if (unique_total > 0) return 3 * uint64_t{unique_agree} >= 2 * uint64_t{unique_total};
  if (any_total > 0) return 3 * uint64_t{any_agree} >= 2 * uint64_t{any_total};
  return true;
}

}  // namespace meshlog
