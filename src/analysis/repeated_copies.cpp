// Based on: Doboš, Mitra, Steed, "3D Timeline" (2014), §5.2 Repeated Copying Detection, Fig. 5.
//
// The paper's loop: pick a seed, take the shortest seed vector as the line and the spacing, keep
// the members whose vector from the seed is parallel to it and a whole multiple of its length,
// accept >= 3 of them as a row, remove the row and repeat. Where this file differs, and why:
// - When a seed vector gives fewer than 3 members the paper drops that neighbour from the group;
//   we only move on to the next vector, because the neighbour may well belong to another row
//   (two interleaved rows would otherwise lose members).
// - A row is the run of consecutive multiples through the seed: the modulo check alone accepts a
//   point at 4T when 3T is missing, which is not equal spacing.
// - Members are looked up at seed + k * T in a hash grid instead of by scanning the group, and
//   only the 64 nearest neighbours of a seed are tried as T (the spacing of a row is the distance
//   to a row neighbour, which is among the nearest points unless the group is a dense cloud):
//   groups of thousands of copies must not take N^3.
#include "analysis/repeated_copies.hpp"

#include <Eigen/Geometry>  // cross
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <unordered_map>
#include <utility>

namespace meshlog {

namespace {

constexpr size_t kMaxSeedVectors = 64;

using CellKey = std::array<int64_t, 3>;

struct CellHash {
  size_t operator()(const CellKey& key) const {
    uint64_t h = 1469598103934665603ull;
    for (int64_t v : key) {
      h ^= static_cast<uint64_t>(v);
      h *= 1099511628211ull;
    }
    return static_cast<size_t>(h);
  }
};

// Buckets points into cubes of side `cell`, so the points within cell / 2 of a query are in the
// 2 x 2 x 2 cubes nearest to it. Far or huge coordinates are clamped into the outermost cells:
// that makes those cells crowded, never wrong, because every candidate is checked by distance
// afterwards.
class PointGrid {
 public:
  PointGrid(const std::vector<Vec3>& points, const std::vector<char>& usable, double cell)
      : cell_(cell) {
    for (uint32_t i = 0; i < points.size(); ++i) {
      if (usable[i]) cells_[key(points[i], 0)].push_back(i);
    }
  }

  template <class Visit>
  void visit_near(const Vec3& q, Visit&& visit) const {
    // The lower of the two cells per axis: the ball around q starts in it and ends in the next.
    const CellKey base = key(q, -0.5);
    for (int dx = 0; dx <= 1; ++dx) {
      for (int dy = 0; dy <= 1; ++dy) {
        for (int dz = 0; dz <= 1; ++dz) {
          auto it = cells_.find({base[0] + dx, base[1] + dy, base[2] + dz});
          if (it == cells_.end()) continue;
          for (uint32_t i : it->second) visit(i);
        }
      }
    }
  }

 private:
  static int64_t coordinate(double x, double cell, double shift) {
    double c = std::floor(x / cell + shift);
    if (!(c > -1e15)) c = -1e15;  // also catches NaN
    if (c > 1e15) c = 1e15;
    return static_cast<int64_t>(c);
  }
  CellKey key(const Vec3& p, double shift) const {
    return {coordinate(p.x(), cell_, shift), coordinate(p.y(), cell_, shift),
            coordinate(p.z(), cell_, shift)};
  }

  double cell_;
  std::unordered_map<CellKey, std::vector<uint32_t>, CellHash> cells_;
};

// The member for multiple k of spacing u from the seed: an alive, unused point passing both
// checks of Fig. 5, the nearest to seed + k * u when several do. -1 when there is none.
int64_t find_member(const std::vector<Vec3>& points, const PointGrid& grid,
                    const std::vector<char>& alive, const std::vector<char>& used, uint32_t seed,
                    const Vec3& u, int64_t k, double tolerance) {
  const Vec3& s = points[seed];
  const double length = u.stableNorm();  // no overflow for huge coordinates
  if (!(length > 0) || !std::isfinite(length)) return -1;
  const Vec3 direction = u / length;
  const Vec3 expected = s + static_cast<double>(k) * u;
  int64_t best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  grid.visit_near(expected, [&](uint32_t i) {
    if (!alive[i] || used[i]) return;
    const Vec3 w = points[i] - s;
    // Parallel check: the distance of the point from the line through the seed along u.
    if (w.cross(direction).norm() > tolerance) return;
    // Modulo check: the position along the line must sit at the k-th whole multiple. (Unit
    // direction first: squaring a huge length would overflow.)
    const double t = w.dot(direction) / length;
    if (std::llround(t) != k || std::abs(t - static_cast<double>(k)) * length > tolerance) return;
    const double distance = (points[i] - expected).norm();
    if (distance < best_distance) {
      best_distance = distance;
      best = i;
    }
  });
  return best;
}

// The run of consecutive multiples of u through the seed, in order along u.
std::vector<uint32_t> walk_row(const std::vector<Vec3>& points, const PointGrid& grid,
                               const std::vector<char>& alive, std::vector<char>& used,
                               uint32_t seed, const Vec3& u, double tolerance, size_t alive_count) {
  std::vector<uint32_t> forward;
  std::vector<uint32_t> backward;
  used[seed] = 1;
  for (int direction : {1, -1}) {
    auto& out = direction > 0 ? forward : backward;
    // Each multiple takes one more alive point, so the walk ends within alive_count steps.
    for (int64_t k = direction; static_cast<size_t>(std::abs(k)) <= alive_count; k += direction) {
      const int64_t member = find_member(points, grid, alive, used, seed, u, k, tolerance);
      if (member < 0) break;
      used[member] = 1;
      out.push_back(static_cast<uint32_t>(member));
    }
  }
  std::vector<uint32_t> row(backward.rbegin(), backward.rend());
  row.push_back(seed);
  row.insert(row.end(), forward.begin(), forward.end());
  for (uint32_t i : row) used[i] = 0;
  return row;
}

// Orients a row so that the first coordinate of its step that is not negligible is positive.
void orient(CopyRow& row) {
  const double length = row.step.norm();
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(row.step[axis]) <= 1e-6 * length) continue;
    if (row.step[axis] < 0) {
      row.step = -row.step;
      std::reverse(row.members.begin(), row.members.end());
    }
    return;
  }
}

}  // namespace

std::vector<CopyRow> repeated_copies(const std::vector<Vec3>& centroids, double tolerance,
                                     const std::vector<char>& seeds) {
  if (!(tolerance > 0)) tolerance = 0;
  const size_t n = centroids.size();
  std::vector<CopyRow> rows;
  if (n < 3 || n > std::numeric_limits<uint32_t>::max()) return rows;

  std::vector<char> alive(n, 0);
  size_t alive_count = 0;
  for (size_t i = 0; i < n; ++i) {
    if (centroids[i].allFinite()) {
      alive[i] = 1;
      ++alive_count;
    }
  }
  // Both checks passing puts a point within sqrt(2) * tolerance of its expected place; cells of
  // twice that keep every such point in the 8 cells nearest to it. A zero tolerance still needs
  // a positive cell: the clamping then merges everything into few cells, slow but exact.
  const double reach = std::sqrt(2.0) * tolerance;
  const PointGrid grid(centroids, alive, std::max(2 * reach, std::numeric_limits<double>::min()));
  std::vector<char> used(n, 0);

  std::vector<std::pair<double, uint32_t>> neighbours;
  for (uint32_t seed = 0; seed < n && alive_count >= 3; ++seed) {
    if (!alive[seed] || (!seeds.empty() && (seed >= seeds.size() || !seeds[seed]))) continue;
    neighbours.clear();
    for (uint32_t i = 0; i < n; ++i) {
      if (i == seed || !alive[i]) continue;
      // Squared: the order is the same and sqrt is the cost. A coincident point gives no
      // direction; it is never the spacing.
      const double distance2 = (centroids[i] - centroids[seed]).squaredNorm();
      if (distance2 > tolerance * tolerance) neighbours.emplace_back(distance2, i);
    }
    const size_t tried = std::min(neighbours.size(), kMaxSeedVectors);
    std::partial_sort(neighbours.begin(), neighbours.begin() + static_cast<ptrdiff_t>(tried),
                      neighbours.end());
    for (size_t v = 0; v < tried; ++v) {
      const Vec3 u = centroids[neighbours[v].second] - centroids[seed];
      std::vector<uint32_t> members =
          walk_row(centroids, grid, alive, used, seed, u, tolerance, alive_count);
      if (members.size() < 3) continue;
      CopyRow row;
      // The end-to-end spacing averages out the noise of the one neighbour that defined u.
      row.step = (centroids[members.back()] - centroids[members.front()]) /
                 static_cast<double>(members.size() - 1);
      row.members = std::move(members);
      orient(row);
      for (uint32_t i : row.members) alive[i] = 0;
      alive_count -= row.members.size();
      rows.push_back(std::move(row));
      break;
    }
    // With no row through it now, the seed can be in none later either: the alive set only
    // shrinks.
    if (alive[seed]) {
      alive[seed] = 0;
      --alive_count;
    }
  }
  return rows;
}

}  // namespace meshlog
