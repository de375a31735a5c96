#include "analysis/part_copy.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iterator>

namespace meshlog {

namespace {

// The same triangle from any corner, the same way round: its smallest index first.
std::array<uint32_t, 3> canonical(const std::array<uint32_t, 3>& t) {
  const size_t first = size_t(std::min_element(t.begin(), t.end()) - t.begin());
  return {t[first], t[(first + 1) % 3], t[(first + 2) % 3]};
}

std::vector<double> coordinates_of(std::span<const Vec3> points) {
  std::vector<double> out;
  out.reserve(3 * points.size());
  for (const Vec3& p : points) out.insert(out.end(), {p.x(), p.y(), p.z()});
  return out;
}

// The direction of the sorted projections: no axis and no diagonal, so the vertices of a part
// drawn on a grid (rings of a bottle, rows of a plate) rarely share a projection.
const Vec3 kAlong = Vec3(0.5773, 0.6184, 0.5331).normalized();

double projection(const Vec3& p) {
  const double d = kAlong.dot(p);
  return std::isfinite(d) ? d : 0;  // a non-finite vertex is near nothing (the distance test)
}

std::array<Eigen::Matrix3d, 24> make_quarter_turns() {
  std::array<Eigen::Matrix3d, 24> out;
  size_t n = 0;
  out[n++] = Eigen::Matrix3d::Identity();
  int perm[3] = {0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
      for (int k = 0; k < 3; ++k) r(perm[k], k) = (signs >> k & 1) ? -1 : 1;
      if (r.determinant() < 0 || r.isIdentity()) continue;
      out[n++] = r;
    }
  } while (std::next_permutation(perm, perm + 3));
  return out;
}

}  // namespace

const std::array<Eigen::Matrix3d, 24>& quarter_turns() {
  static const std::array<Eigen::Matrix3d, 24> turns = make_quarter_turns();
  return turns;
}

CopyTest::CopyTest(const PartSurface& original) : original_(original) {
  along_.reserve(original.positions.size());
  for (size_t v = 0; v < original.positions.size(); ++v)
    along_.push_back({projection(original.positions[v]), uint32_t(v)});
  std::sort(along_.begin(), along_.end());
  triangles_.reserve(original.triangles.size());
  for (const auto& t : original.triangles) triangles_.push_back(canonical(t));
  std::sort(triangles_.begin(), triangles_.end());
}

Vec3 CopyTest::direction() {
  return kAlong;
}

size_t CopyTest::near(const Vec3& p, double eps, uint32_t& first) const {
  constexpr size_t kLongRun = 32;
  const double at = projection(p);
  size_t count = 0, scanned = 0;
  auto it =
      std::lower_bound(along_.begin(), along_.end(), std::pair<double, uint32_t>(at - eps, 0));
  for (; it != along_.end() && it->first <= at + eps && count < 2; ++it) {
    if (++scanned > kLongRun) {
      if (!tree_) tree_.emplace(coordinates_of(original_.positions), 3);
      const double query[3] = {p.x(), p.y(), p.z()};
      const std::vector<Neighbor> hits = tree_->within(query, eps, 2);
      if (!hits.empty()) first = hits[0].index;
      return hits.size();
    }
    if (!((original_.positions[it->second] - p).squaredNorm() <= eps * eps)) continue;
    if (count == 0) first = it->second;
    ++count;
  }
  return count;
}

bool CopyTest::is_copy(const PartSurface& copy, const Eigen::Matrix3d& rotation, const Vec3& shift,
                       double eps) const {
  const size_t n = copy.positions.size();
  if (n == 0 || n != original_.positions.size() ||
      copy.triangles.size() != original_.triangles.size())
    return false;
  // The copy's vertices brought into the original's frame, numbered as the original's that
  // they match (filled as they are matched).
  const Eigen::Matrix3d back = rotation.transpose();
  std::vector<Vec3> copy_back(n);
  std::vector<uint32_t> to_original(n);
  std::vector<uint8_t> taken(n, 0);
  for (size_t v = 0; v < n; ++v) {
    const Vec3 p = back * (copy.positions[v] - shift);
    uint32_t match = 0;
    if (near(p, eps, match) != 1 || taken[match]) return false;
    taken[match] = 1;
    to_original[v] = match;
    copy_back[match] = p;
  }
  std::vector<std::array<uint32_t, 3>> mapped;
  mapped.reserve(copy.triangles.size());
  for (const auto& t : copy.triangles) {
    if (t[0] >= n || t[1] >= n || t[2] >= n) return false;
    mapped.push_back(canonical({to_original[t[0]], to_original[t[1]], to_original[t[2]]}));
  }
  std::sort(mapped.begin(), mapped.end());
  if (mapped == triangles_) return true;
  // Another triangulation of the same surface? The triangles only one side has, each sampled on
  // the triangles only the other side has (where the same quads were split otherwise): both in
  // the original's indices, the copy's vertices renumbered by the matching.
  std::vector<std::array<uint32_t, 3>> only_copy, only_original;
  std::set_difference(mapped.begin(), mapped.end(), triangles_.begin(), triangles_.end(),
                      std::back_inserter(only_copy));
  std::set_difference(triangles_.begin(), triangles_.end(), mapped.begin(), mapped.end(),
                      std::back_inserter(only_original));
  auto lies_on = [eps](std::span<const Vec3> positions,
                       const std::vector<std::array<uint32_t, 3>>& triangles,
                       std::span<const Vec3> other_positions,
                       const std::vector<std::array<uint32_t, 3>>& other_triangles) {
    const TriangleTree other(other_positions, other_triangles);
    TriangleTree::Cursor cursor;
    for (const auto& t : triangles) {
      const Vec3 &a = positions[t[0]], &b = positions[t[1]], &c = positions[t[2]];
      for (const Vec3& q :
           {Vec3((a + b + c) / 3), Vec3((a + b) / 2), Vec3((b + c) / 2), Vec3((c + a) / 2)})
        if (!other.within(q, eps, cursor)) return false;
    }
    return true;
  };
  return lies_on(copy_back, only_copy, original_.positions, only_original) &&
         lies_on(original_.positions, only_original, copy_back, only_copy);
}

PartComparison moved_comparison(PartComparison c, const Eigen::Matrix3d& rotation,
                                const Vec3& shift) {
  const Eigen::Matrix3d& r = rotation;
  // x -> R x + s conjugates old -> Q x + t into x -> R Q R^T x + R t + s - R Q R^T s.
  RigidMotion motion;
  motion.rotation = r * c.motion.rotation * r.transpose();
  motion.translation = r * c.motion.translation + shift - motion.rotation * shift;
  c.centre = r * c.centre + shift;
  describe_motion(c, motion);
  // Box sides are lengths along the model's axes: a quarter turn permutes them.
  const Eigen::Matrix3d lengths = r.cwiseAbs();
  c.size_before = lengths * c.size_before;
  c.size_after = lengths * c.size_after;
  for (Region& region : c.regions) {
    const Vec3 a = r * region.box_min + shift, b = r * region.box_max + shift;
    region.box_min = a.cwiseMin(b);
    region.box_max = a.cwiseMax(b);
    region.centroid = r * region.centroid + shift;
  }
  return c;
}

}  // namespace meshlog
