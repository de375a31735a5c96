// Based on: 3D Timeline (Doboš, Mitra, Steed 2014), §4.1 "Correspondence estimation", eq. 2:
// E_S = ||C[w, h, d] - C'[w', h', d']||, used "to first group self-similar components in each
// keyframe independently" (Fig. 4, step 1).
#include "analysis/self_similarity_groups.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "analysis/descriptor_errors.hpp"

namespace meshlog {

namespace {

constexpr double kRelative = 1e-4;  // relative size tolerance: well above float noise (~1e-6)

uint32_t find(std::vector<uint32_t>& parent, uint32_t v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

// Grid g holds the parts of octaves g - 1 and g of |extents| (octave k: |e| < base * 2^(k+1),
// octave 0 also everything smaller). Within grid g every similar pair is closer than one cell
// along each extent and, for g >= 1, along log area, so the 3^3 (3^4) neighbouring cells hold
// all candidates.
struct CellKey {
  int grid;
  int64_t x, y, z, a;
  bool operator==(const CellKey&) const = default;
};

struct CellHash {
  size_t operator()(const CellKey& k) const {
    uint64_t h = static_cast<uint64_t>(k.grid) * 0x9E3779B97F4A7C15ull;
    for (int64_t v : {k.x, k.y, k.z, k.a})
      h = (h ^ static_cast<uint64_t>(v)) * 0xff51afd7ed558ccdull;
    return static_cast<size_t>(h ^ (h >> 29));
  }
};

struct Cell {
  std::vector<uint32_t> members;
  uint32_t representative = 0;
  bool one_set = true;  // all members were in representative's set (sets only ever grow)
};

}  // namespace

bool self_similar(const Component& a, const Component& b, double absolute_tolerance) {
  const double largest = std::max(a.extents.norm(), b.extents.norm());
  const double tolerance = std::max(absolute_tolerance, kRelative * largest);
  if (!(shape_error(a, b) <= tolerance)) return false;
  if (!(largest > 0)) return true;
  const double r = tolerance / largest;
  return std::abs(a.area - b.area) <= 2 * r * std::max(a.area, b.area);
}

Groups self_similarity_groups(std::span<const Component> components, double absolute_tolerance) {
  const size_t n = components.size();
  Groups out;
  out.group.assign(n, 0);
  if (n == 0) return out;

  double largest = 0;
  for (const Component& c : components)
    if (std::isfinite(c.extents.norm())) largest = std::max(largest, c.extents.norm());
  // A floor under the tolerance bounds the number of octaves (~27) and the cell coordinates
  // (< 1e4 per axis); it only makes cells larger, never misses a pair.
  const double tolerance = std::max(
      {absolute_tolerance, 1e-12 * largest, std::numeric_limits<double>::min() / kRelative});
  const double base = tolerance / kRelative;
  const double margin = 1 + 1e-6;  // for rounding in the octave and the cell arithmetic
  const double area_bin = -std::log1p(-2 * kRelative) * margin;

  const auto octave = [&](const Component& c) {
    const double norm = c.extents.norm();
    if (!(norm >= 2 * base) || !std::isfinite(norm)) return 0;
    return std::max(0, static_cast<int>(std::floor(std::log2(norm / base))));
  };
  const auto key = [&](const Component& c, int grid) {
    // Similar pairs within octaves grid-1, grid differ by at most base * 1e-4 * 2^(grid+1).
    const double size = tolerance * std::ldexp(1.0, grid + 1) * margin;
    CellKey k{grid, 0, 0, 0, 0};
    k.x = static_cast<int64_t>(std::floor(std::min(c.extents.x(), 1e300) / size));
    k.y = static_cast<int64_t>(std::floor(std::min(c.extents.y(), 1e300) / size));
    k.z = static_cast<int64_t>(std::floor(std::min(c.extents.z(), 1e300) / size));
    if (grid >= 1)  // octave 0 may have any relative area tolerance, so no area bins there
      k.a = c.area > 0 && std::isfinite(c.area)
                ? static_cast<int64_t>(std::floor(std::log(c.area) / area_bin))
                : std::numeric_limits<int32_t>::min();
    return k;
  };

  std::vector<uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  std::unordered_map<CellKey, Cell, CellHash> cells;
  for (uint32_t i = 0; i < n; ++i) {
    const Component& c = components[i];
    if (!c.extents.allFinite()) continue;  // its own group
    const int k = octave(c);
    for (int grid : {k, k + 1}) {
      const CellKey center = key(c, grid);
      const int64_t da = grid >= 1 ? 1 : 0;
      for (int64_t dx = -1; dx <= 1; ++dx)
        for (int64_t dy = -1; dy <= 1; ++dy)
          for (int64_t dz = -1; dz <= 1; ++dz)
            for (int64_t d4 = -da; d4 <= da; ++d4) {
              const auto found =
                  cells.find({grid, center.x + dx, center.y + dy, center.z + dz, center.a + d4});
              if (found == cells.end()) continue;
              Cell& cell = found->second;
              if (cell.one_set && find(parent, cell.representative) == find(parent, i)) continue;
              for (uint32_t m : cell.members) {
                const uint32_t rm = find(parent, m), ri = find(parent, i);
                if (rm != ri && self_similar(components[m], c, absolute_tolerance)) parent[rm] = ri;
              }
              if (!cell.one_set) {
                const uint32_t root = find(parent, cell.representative);
                cell.one_set = std::all_of(cell.members.begin(), cell.members.end(),
                                           [&](uint32_t m) { return find(parent, m) == root; });
              }
            }
    }
    for (int grid : {k, k + 1}) {
      Cell& cell = cells[key(c, grid)];
      if (cell.members.empty())
        cell.representative = i;
      else if (cell.one_set)
        cell.one_set = find(parent, cell.representative) == find(parent, i);
      cell.members.push_back(i);
    }
  }

  std::vector<int64_t> number(n, -1);
  for (size_t i = 0; i < n; ++i) {
    const uint32_t root = find(parent, static_cast<uint32_t>(i));
    if (number[root] < 0) number[root] = out.count++;
    out.group[i] = static_cast<uint32_t>(number[root]);
  }
  return out;
}

}  // namespace meshlog
