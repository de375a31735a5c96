// Based on: 3D Timeline (Doboš, Mitra, Steed 2014), §4.1 "Part-based hierarchy": "a parent C_P
// of a component C is the one that contains its bounding box and has the largest volume".
#include "analysis/part_hierarchy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace meshlog {

namespace {

// Corner k of a component's box: bit j of k picks the + or - side along axis j.
Vec3 corner(const Component& c, int k) {
  Vec3 local;
  for (int j = 0; j < 3; ++j) local[j] = ((k >> j) & 1 ? 0.5 : -0.5) * c.extents[j];
  return c.box_center + c.axes * local;
}

// Rank order: larger volume, then larger area, then lower index first.
bool ranks_higher(const Component& a, size_t ia, const Component& b, size_t ib) {
  if (a.volume != b.volume) return a.volume > b.volume;
  if (a.area != b.area) return a.area > b.area;
  return ia < ib;
}

// Who may be a parent at all: strictly larger volume, or equal volume and larger area.
bool outranks(const Component& a, const Component& b) {
  return a.volume > b.volume || (a.volume == b.volume && a.area > b.area);
}

struct CellKey {
  int level;
  int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};

struct CellHash {
  size_t operator()(const CellKey& k) const {
    uint64_t h = static_cast<uint64_t>(k.level) * 0x9E3779B97F4A7C15ull;
    for (int64_t v : {k.x, k.y, k.z}) h = (h ^ static_cast<uint64_t>(v)) * 0xff51afd7ed558ccdull;
    return static_cast<size_t>(h ^ (h >> 32));
  }
};

}  // namespace

bool box_contains(const Component& outer, const Component& inner, double tolerance) {
  const Vec3 half = outer.extents / 2 + Vec3::Constant(tolerance);
  const Eigen::Matrix3d to_local = outer.axes.transpose();
  for (int k = 0; k < 8; ++k) {
    const Vec3 q = to_local * (corner(inner, k) - outer.box_center);
    if ((q.cwiseAbs().array() > half.array()).any()) return false;
  }
  return true;
}

std::vector<int32_t> part_hierarchy(std::span<const Component> components, double tolerance) {
  const size_t n = components.size();
  std::vector<int32_t> parent(n, -1);
  if (n < 2) return parent;

  // Axis-aligned bounds of every box grown by the tolerance: a container's bounds always hold
  // the centre of what it contains, so a point query on the centre finds every candidate.
  std::vector<Vec3> lo(n), hi(n);
  double smallest = std::numeric_limits<double>::infinity(), span_all = 0;
  Vec3 all_lo = Vec3::Constant(std::numeric_limits<double>::infinity()), all_hi = -all_lo;
  for (size_t i = 0; i < n; ++i) {
    const Component& c = components[i];
    const Vec3 half = c.axes.cwiseAbs() * (c.extents / 2) + Vec3::Constant(tolerance);
    lo[i] = c.box_center - half;
    hi[i] = c.box_center + half;
    if (!lo[i].allFinite() || !hi[i].allFinite()) continue;  // never stored, never a parent
    all_lo = all_lo.cwiseMin(lo[i]);
    all_hi = all_hi.cwiseMax(hi[i]);
    const double size = (hi[i] - lo[i]).maxCoeff();
    if (size > 0) smallest = std::min(smallest, size);
  }
  span_all = (all_hi - all_lo).maxCoeff();
  if (!std::isfinite(span_all)) return parent;  // no finite box at all, or bounds overflow
  if (!(span_all > 0)) span_all = 1;            // every box is one point: one cell holds all
  if (!std::isfinite(smallest)) smallest = span_all;
  // Level L has cells of size base * 2^L; at most ~40 levels, however varied the part sizes.
  const double base = std::max(smallest, span_all * std::ldexp(1.0, -40));
  const auto level_of = [&](size_t i) {
    const double size = (hi[i] - lo[i]).maxCoeff();
    int level = 0;
    while (level < 80 && base * std::ldexp(1.0, level) < size) ++level;
    return level;
  };
  // Cell coordinates count from the lower corner of all bounds: at most 2^40 per axis.
  const auto cell = [&](double v, int axis, int level) {
    return static_cast<int64_t>(std::floor((v - all_lo[axis]) / (base * std::ldexp(1.0, level))));
  };

  std::unordered_map<CellKey, std::vector<uint32_t>, CellHash> grid;
  int top_level = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!lo[i].allFinite() || !hi[i].allFinite()) continue;
    const int level = level_of(i);
    top_level = std::max(top_level, level);
    // Cells are as large as the box, so it touches at most 2 cells per axis.
    for (int64_t x = cell(lo[i].x(), 0, level); x <= cell(hi[i].x(), 0, level); ++x)
      for (int64_t y = cell(lo[i].y(), 1, level); y <= cell(hi[i].y(), 1, level); ++y)
        for (int64_t z = cell(lo[i].z(), 2, level); z <= cell(hi[i].z(), 2, level); ++z)
          grid[{level, x, y, z}].push_back(static_cast<uint32_t>(i));
  }

  std::vector<uint32_t> candidates;
  for (size_t i = 0; i < n; ++i) {
    const Component& c = components[i];
    const Vec3& p = c.box_center;
    if (!p.allFinite() || !(p.array() >= all_lo.array()).all() ||
        !(p.array() <= all_hi.array()).all())
      continue;
    candidates.clear();
    for (int level = 0; level <= top_level; ++level) {
      const auto found =
          grid.find({level, cell(p.x(), 0, level), cell(p.y(), 1, level), cell(p.z(), 2, level)});
      if (found == grid.end()) continue;
      for (uint32_t j : found->second)
        if (j != i && outranks(components[j], c) && (p.array() >= lo[j].array()).all() &&
            (p.array() <= hi[j].array()).all())
          candidates.push_back(j);
    }
    std::sort(candidates.begin(), candidates.end(), [&](uint32_t a, uint32_t b) {
      return ranks_higher(components[a], a, components[b], b);
    });
    for (uint32_t j : candidates)
      if (box_contains(components[j], c, tolerance)) {
        parent[i] = static_cast<int32_t>(j);
        break;
      }
  }
  return parent;
}

}  // namespace meshlog
