// Beyond the paper: §4.1 makes the correspondence survive a rotation of the whole model (eq. 3),
// but its operations would still list every part as moved. One robust fit over the matched parts
// finds the model's own transform, reported once; each part's ops are then measured after it.
#include "analysis/fit_model_transform.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "analysis/compare_parts.hpp"
#include "util/kd_tree.hpp"
#include "util/parallel.hpp"

namespace meshlog {

namespace {

constexpr size_t kCandidates = 16;
constexpr size_t kInlierSample = 512;
constexpr size_t kShapeNeighbours = 1;

bool unchanged(const Component& a, const Component& b) {
  return a.polygons == b.polygons && a.centroid == b.centroid && a.extents == b.extents;
}

Vec3 apply(const Similarity& s, const Vec3& x) {
  return s.scale * (s.rotation * x) + s.translation;
}

// Counts the old parts (evenly sampled, at most kInlierSample) that a transform lays onto some
// new part: centroid and scaled PCA extents within `reach`. Counted against the new frame itself,
// not against a matching: a rotation-blind matching of a model with many twins pairs many of them
// wrongly, while the right transform still lays every old part onto a new one.
class Inliers {
 public:
  Inliers(const Keyframe& before, const Keyframe& after, double reach)
      : before_(before), after_(after), reach_(reach) {
    std::vector<double> coordinates;
    for (const Component& b : after.components)
      coordinates.insert(coordinates.end(), {b.centroid.x(), b.centroid.y(), b.centroid.z()});
    centres_ = KdTree(std::move(coordinates), 3);
    stride_ = std::max<size_t>(1, before.components.size() / kInlierSample);
    size_t sampled = 0;
    for (size_t p = 0; p < before.components.size(); p += stride_) ++sampled;
    // Of both frames: a transform that lays 4 of 6 old parts onto 26 new ones explains neither.
    sampled_ = sampled;
    needed_ = std::max(sampled, std::min(after.components.size(), kInlierSample));
  }

  // The share to beat: more than half of this many parts (the larger frame's, sampled).
  size_t needed() const { return needed_; }
  size_t sampled() const { return sampled_; }

  // At most how many old parts count(t) can give for a similarity t of scale `s` that lays old
  // part p within reach of new part c (as a try's own transform does: see fit_model_transform):
  // t keeps distances times s, so an old part q it lays within reach of a new part q' has
  // |b_q' - b_c| within 2 * reach of s * |a_q - a_p|, and q' the extents of q scaled. Counted
  // only until it passes `enough`.
  size_t most(uint32_t p, uint32_t c, double s, size_t enough) const {
    const Vec3& a_p = before_.components[p].centroid;
    const Vec3& b_c = after_.components[c].centroid;
    std::vector<std::pair<double, uint32_t>> around;  // (distance from b_c, new part), sorted
    around.reserve(after_.components.size());
    for (uint32_t k = 0; k < after_.components.size(); ++k)
      around.push_back({(after_.components[k].centroid - b_c).norm(), k});
    std::sort(around.begin(), around.end());
    size_t count = 0;
    for (size_t q = 0; q < before_.components.size() && count <= enough; q += stride_) {
      const Component& a = before_.components[q];
      const double d = s * (a.centroid - a_p).norm();
      auto it = std::lower_bound(around.begin(), around.end(),
                                 std::pair<double, uint32_t>{d - 2 * reach_, 0});
      for (; it != around.end() && it->first <= d + 2 * reach_; ++it) {
        if ((s * a.extents - after_.components[it->second].extents).norm() <= reach_) {
          ++count;
          break;
        }
      }
    }
    return count;
  }

  // (count, area of the new parts hit); the (old, new) pairs through `out` when given.
  std::pair<size_t, double> count(const Similarity& t,
                                  std::vector<std::pair<uint32_t, uint32_t>>* out = nullptr) const {
    double area = 0;
    size_t count = 0;
    for (size_t p = 0; p < before_.components.size(); p += stride_) {
      const Component& a = before_.components[p];
      const Vec3 x = apply(t, a.centroid);
      const double query[3] = {x.x(), x.y(), x.z()};
      for (const Neighbor& n : centres_.within(query, reach_, 4)) {
        const Component& b = after_.components[n.index];
        if ((t.scale * a.extents - b.extents).norm() > reach_) continue;
        ++count;
        area += b.area;
        if (out) out->push_back({uint32_t(p), n.index});
        break;
      }
    }
    return {count, area};
  }

 private:
  const Keyframe& before_;
  const Keyframe& after_;
  double reach_;
  KdTree centres_;
  size_t stride_ = 1;
  size_t needed_ = 0;
  size_t sampled_ = 0;
};

double reach_of(const Keyframe& before, const Keyframe& after, double tolerance) {
  return std::max(10 * tolerance, 1e-3 * std::max(before.scale, after.scale));
}

}  // namespace

bool model_in_place(const Keyframe& before, const Keyframe& after, double tolerance) {
  const Inliers inliers(before, after, reach_of(before, after, tolerance));
  return 2 * inliers.count(Similarity{}).first >= inliers.needed();
}

std::optional<Similarity> fit_model_transform(const Keyframe& before, const Keyframe& after,
                                              std::span<const std::pair<uint32_t, uint32_t>> pairs,
                                              double tolerance) {
  if (pairs.size() < 2) return std::nullopt;
  size_t same = 0;
  for (auto [p, c] : pairs) same += unchanged(before.components[p], after.components[c]);
  if (2 * same >= pairs.size()) return std::nullopt;

  const double scale = std::max(before.scale, after.scale);
  const double reach = reach_of(before, after, tolerance);
  std::vector<size_t> order(pairs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) {
    return before.components[pairs[x].first].area > before.components[pairs[y].first].area;
  });
  if (order.size() > kCandidates) order.resize(kCandidates);
  // Candidate pairs: each of those parts with its matched partner and with the new parts nearest
  // to it in shape (PCA extents), since a rotation-blind matching may have paired it wrongly.
  std::vector<std::pair<uint32_t, uint32_t>> tries;
  {
    std::vector<double> coordinates;
    for (const Component& b : after.components)
      coordinates.insert(coordinates.end(), {b.extents.x(), b.extents.y(), b.extents.z()});
    const KdTree shapes(std::move(coordinates), 3);
    for (size_t i : order) {
      const auto [p, c] = pairs[i];
      tries.push_back({p, c});
      const Vec3& e = before.components[p].extents;
      const double query[3] = {e.x(), e.y(), e.z()};
      for (const Neighbor& n : shapes.nearest(query, kShapeNeighbours + 1)) {
        if (n.index != c && tries.size() < kCandidates * (kShapeNeighbours + 1))
          tries.push_back({p, n.index});
      }
    }
  }

  const Inliers counter(before, after, reach);
  const size_t needed = counter.needed();

  // Most parts where they were: the model did not move (model_in_place, on the index built here).
  if (2 * counter.count(Similarity{}).first >= needed) return std::nullopt;

  // The model's transform as one try registers it; nothing for a pair that would not be an
  // inlier of its own transform (its boxes differ beyond what the scale explains), on which no
  // registration is spent.
  auto transform_of = [&](const std::pair<uint32_t, uint32_t>& tried) -> std::optional<Similarity> {
    const auto [p, c] = tried;
    const Component& a = before.components[p];
    const Component& b = after.components[c];
    double s = a.area > 0 && b.area > 0 ? std::sqrt(b.area / a.area) : 1.0;
    if (!std::isfinite(s) || std::abs(s - 1) <= 1e-6) s = 1;
    if ((s * a.extents - b.extents).norm() > reach) return std::nullopt;
    // No registration where no transform that lays this pair onto each other could be taken
    // (more than half the parts needed, below): the bound is of such transforms, and a try's
    // own is kept only when it is one (after the registration).
    if (2 * counter.most(p, c, s, needed / 2) <= needed) return std::nullopt;
    // The old part scaled about its centroid, then registered rigidly.
    Similarity pre;
    pre.scale = s;
    pre.translation = (1 - s) * a.centroid;
    CompareOptions options;
    options.tolerance = tolerance;
    options.regions = false;
    options.motion_only = true;
    const PartComparison fit =
        compare_parts(before.surface(p), a, after.surface(c), b, options, pre);
    Similarity t;
    t.rotation = fit.motion.rotation;
    t.scale = s;
    t.translation = fit.motion.rotation * pre.translation + fit.motion.translation;
    // A transform found from a pair lays that pair onto each other, or it is no evidence.
    if ((apply(t, a.centroid) - b.centroid).norm() > reach) return std::nullopt;
    return t;
  };
  // The tries are registered a batch at a time, one on each core, and taken in order: the choice
  // and the early stop are those of one thread, at the cost of at most a batch's registrations
  // past the stop.
  std::optional<Similarity> best;
  std::pair<size_t, double> best_count{0, 0};
  const size_t batch = std::max<size_t>(1, max_threads());
  bool done = false;
  for (size_t begin = 0; begin < tries.size() && !done; begin += batch) {
    std::vector<std::optional<Similarity>> fits(std::min(batch, tries.size() - begin));
    parallel_for(fits.size(), [&](size_t k) { fits[k] = transform_of(tries[begin + k]); });
    for (const std::optional<Similarity>& t : fits) {
      if (!t) continue;
      const auto count = counter.count(*t);
      if (count.first > best_count.first ||
          (count.first == best_count.first && count.second > best_count.second)) {
        best = *t;
        best_count = count;
      }
      if (best_count.first >= counter.sampled()) {  // every sampled part is an inlier
        done = true;
        break;
      }
    }
  }
  if (!best || best_count.first < 2 || 2 * best_count.first <= needed) return std::nullopt;

  // Least squares for scale and translation with the rotation kept: the centroids of the inliers.
  std::vector<std::pair<uint32_t, uint32_t>> inliers;
  counter.count(*best, &inliers);
  Vec3 mean_a = Vec3::Zero(), mean_b = Vec3::Zero();
  for (auto [p, c] : inliers) {
    mean_a += before.components[p].centroid;
    mean_b += after.components[c].centroid;
  }
  mean_a /= double(inliers.size());
  mean_b /= double(inliers.size());
  double num = 0, den = 0;
  for (auto [p, c] : inliers) {
    const Vec3 da = best->rotation * (before.components[p].centroid - mean_a);
    const Vec3 db = after.components[c].centroid - mean_b;
    num += da.dot(db);
    den += da.squaredNorm();
  }
  // Centroids too close together to tell a scale (one spot): keep the area's.
  if (den > reach * reach) best->scale = num / den;
  if (std::abs(best->scale - 1) * scale <= tolerance) best->scale = 1;
  best->translation = mean_b - best->scale * (best->rotation * mean_a);

  double moved = 0;
  for (int corner = 0; corner < 8; ++corner) {
    Vec3 x;
    for (int k = 0; k < 3; ++k) x[k] = (corner >> k & 1) ? before.bbox_max[k] : before.bbox_min[k];
    moved = std::max(moved, (apply(*best, x) - x).norm());
  }
  if (moved <= tolerance) return std::nullopt;
  return best;
}

}  // namespace meshlog
