// Based on: Ericson, "Real-Time Collision Detection" (2005), §5.1.5 (closest point on a triangle)
// and §6 (bounding volume hierarchies, top-down median split).
#include "util/triangle_tree.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace meshlog {

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double den = d1 - d3;
    return den > 0 ? Vec3(a + (d1 / den) * ab) : a;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double den = d2 - d6;
    return den > 0 ? Vec3(a + (d2 / den) * ac) : a;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double den = (d4 - d3) + (d5 - d6);
    return den > 0 ? Vec3(b + ((d4 - d3) / den) * (c - b)) : b;
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) {
    // Degenerate (collinear) triangle that fell through: the nearest of its three edges.
    auto on_segment = [&](const Vec3& s, const Vec3& e) {
      const Vec3 d = e - s;
      const double len = d.squaredNorm();
      const double t = len > 0 ? std::clamp((p - s).dot(d) / len, 0.0, 1.0) : 0.0;
      return Vec3(s + t * d);
    };
    Vec3 best = on_segment(a, b);
    for (const Vec3& q : {on_segment(b, c), on_segment(c, a)}) {
      if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
    }
    return best;
  }
  const double v = vb / sum, w = vc / sum;
  return a + ab * v + ac * w;
}

TriangleTree::TriangleTree(std::span<const Vec3> positions,
                           std::span<const std::array<uint32_t, 3>> triangles) {
  const size_t n = triangles.size();
  triangles_.reserve(n);
  boxes_.reserve(n);
  std::vector<Vec3> centres;
  centres.reserve(n);
  for (const auto& t : triangles) {
    const Vec3 &a = positions[t[0]], &b = positions[t[1]], &c = positions[t[2]];
    triangles_.push_back({a, b, c});
    boxes_.push_back({a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c)});
    centres.push_back((a + b + c) / 3);
  }
  order_.resize(n);
  for (uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
  if (n == 0) return;
  nodes_.reserve(2 * n / 4 + 2);
  nodes_.emplace_back();
  build(0, static_cast<uint32_t>(n), centres, 0);
  // Triangles and their boxes in leaf order, so a leaf's are next to each other in memory.
  std::vector<std::array<Vec3, 3>> triangles_by_slot(n);
  std::vector<std::array<Vec3, 2>> boxes_by_slot(n);
  slot_of_.resize(n);
  for (uint32_t slot = 0; slot < n; ++slot) {
    triangles_by_slot[slot] = triangles_[order_[slot]];
    boxes_by_slot[slot] = boxes_[order_[slot]];
    slot_of_[order_[slot]] = slot;
  }
  triangles_ = std::move(triangles_by_slot);
  boxes_ = std::move(boxes_by_slot);
  root_lo_ = nodes_[0].lo;
  root_hi_ = nodes_[0].hi;
  wide_.reserve(nodes_.size() / 3 + 1);
  if (nodes_[0].leaf) {
    wide_.emplace_back();
    add_child(0, 0);
  } else {
    fold(0);
  }
  nodes_ = {};
  // A sliver's computed normal can point anywhere (its cross product is mostly rounding), so only
  // a triangle with no angle at its first corner below ~0.06° (1e-3 radians) gets a plane: its
  // normal is then off by ~1e-12 radians at most, which the slack of 1e-9 of its longest edge
  // covers many times over.
  planes_.resize(n);
  for (uint32_t slot = 0; slot < n; ++slot) {
    const auto& t = triangles_[slot];
    const Vec3 ab = t[1] - t[0], ac = t[2] - t[0];
    const Vec3 cross = ab.cross(ac);
    const double ab2 = ab.squaredNorm(), ac2 = ac.squaredNorm();
    const double length2 = cross.squaredNorm();
    const double longest2 = std::max({ab2, ac2, (t[2] - t[1]).squaredNorm()});
    if (!(length2 >= 1e-6 * ab2 * ac2) || !(length2 > 0) || !std::isfinite(longest2)) {
      planes_[slot] = {0, 0, 0, 0};  // bounds nothing
      continue;
    }
    const Vec3 unit = cross / std::sqrt(length2);
    planes_[slot] = {unit.x(), unit.y(), unit.z(), 1e-9 * std::sqrt(longest2)};
  }
}

// A lower bound on the squared distance of p to the triangle in `slot`: its distance to the
// triangle's plane, less the slack and 1e-9 of itself for rounding (the exact test is never
// skipped for a triangle it would find within reach).
[[gnu::always_inline]] inline double TriangleTree::plane_bound(const Vec3& p, uint32_t slot) const {
  const auto& e = planes_[slot];
  const Vec3& a = triangles_[slot][0];
  const double d =
      std::abs(e[0] * (p.x() - a.x()) + e[1] * (p.y() - a.y()) + e[2] * (p.z() - a.z()));
  const double bound = d * (1 - 1e-9) - e[3];
  return bound > 0 ? bound * bound : 0;
}

// Fills the node at the back of nodes_ with slots [begin, end) and returns its index. Runs
// before the triangles are put in slot order: triangles_, boxes_ and centres by input index.
uint32_t TriangleTree::build(uint32_t begin, uint32_t end, std::vector<Vec3>& centres, int depth) {
  constexpr uint32_t kLeaf = 4;
  const uint32_t self = static_cast<uint32_t>(nodes_.size() - 1);
  const Vec3 infinity = Vec3::Constant(std::numeric_limits<double>::infinity());
  if (end - begin <= kLeaf) {
    Vec3 lo = infinity, hi = -infinity;
    for (uint32_t s = begin; s < end; ++s) {
      lo = lo.cwiseMin(boxes_[order_[s]][0]);
      hi = hi.cwiseMax(boxes_[order_[s]][1]);
    }
    nodes_[self].lo = lo;
    nodes_[self].hi = hi;
    nodes_[self].a = begin;
    nodes_[self].b = end - begin;
    nodes_[self].leaf = true;
    return self;
  }
  // An inner node's box is its children's together (below); only the centres decide the split.
  Vec3 clo = infinity, chi = -infinity;
  for (uint32_t s = begin; s < end; ++s) {
    clo = clo.cwiseMin(centres[order_[s]]);
    chi = chi.cwiseMax(centres[order_[s]]);
  }
  int axis = 0;
  (chi - clo).maxCoeff(&axis);
  uint32_t mid = begin + (end - begin) / 2;
  const double extent = chi[axis] - clo[axis];
  bool split = false;
  if (depth < kMaxSahDepth && extent > 0 && std::isfinite(extent)) {
    // Binned surface-area heuristic over the centres along the longest axis.
    constexpr int kBins = 16;
    struct Bin {
      Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
      Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
      uint32_t count = 0;
    };
    Bin bins[kBins];
    const double scale = kBins / extent;
    auto bin_of = [&](uint32_t t) {  // clamped before the conversion: no NaN or inf reaches it
      const double at = (centres[t][axis] - clo[axis]) * scale;
      return at >= kBins - 1 ? kBins - 1 : at > 0 ? static_cast<int>(at) : 0;
    };
    for (uint32_t s = begin; s < end; ++s) {
      Bin& b = bins[bin_of(order_[s])];
      b.lo = b.lo.cwiseMin(boxes_[order_[s]][0]);
      b.hi = b.hi.cwiseMax(boxes_[order_[s]][1]);
      ++b.count;
    }
    auto area = [](const Vec3& lo, const Vec3& hi) {
      const Vec3 d = (hi - lo).cwiseMax(0.0);
      return d.x() * d.y() + d.y() * d.z() + d.z() * d.x();
    };
    double right_area[kBins];
    uint32_t right_count[kBins];
    {
      Vec3 lo = bins[kBins - 1].lo, hi = bins[kBins - 1].hi;
      uint32_t count = 0;
      for (int b = kBins - 1; b > 0; --b) {
        lo = lo.cwiseMin(bins[b].lo);
        hi = hi.cwiseMax(bins[b].hi);
        count += bins[b].count;
        right_area[b] = count ? area(lo, hi) : 0;
        right_count[b] = count;
      }
    }
    Vec3 lo = bins[0].lo, hi = bins[0].hi;
    uint32_t count = 0;
    double best = std::numeric_limits<double>::infinity();
    int best_bin = -1;
    for (int b = 0; b + 1 < kBins; ++b) {
      lo = lo.cwiseMin(bins[b].lo);
      hi = hi.cwiseMax(bins[b].hi);
      count += bins[b].count;
      if (count == 0 || right_count[b + 1] == 0) continue;
      const double cost = count * area(lo, hi) + right_count[b + 1] * right_area[b + 1];
      if (cost < best) {
        best = cost;
        best_bin = b;
      }
    }
    if (best_bin >= 0) {
      auto left_end = std::partition(order_.begin() + begin, order_.begin() + end,
                                     [&](uint32_t t) { return bin_of(t) <= best_bin; });
      mid = static_cast<uint32_t>(left_end - order_.begin());
      split = mid > begin && mid < end;
    }
  }
  if (!split) {
    mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                     [&](uint32_t a, uint32_t b) { return centres[a][axis] < centres[b][axis]; });
  }
  nodes_.emplace_back();
  const uint32_t left = build(begin, mid, centres, depth + 1);
  nodes_.emplace_back();
  const uint32_t right = build(mid, end, centres, depth + 1);
  nodes_[self].a = left;
  nodes_[self].b = right;
  nodes_[self].lo = nodes_[left].lo.cwiseMin(nodes_[right].lo);
  nodes_[self].hi = nodes_[left].hi.cwiseMax(nodes_[right].hi);
  return self;
}

TriangleTree::Wide::Wide() {
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < 4; ++k) {
      lo[a][k] = std::numeric_limits<double>::infinity();
      hi[a][k] = -std::numeric_limits<double>::infinity();
    }
}

// Binary node `node` as the next child of Wide node `wide`: a leaf as it is, an inner node
// folded in turn.
void TriangleTree::add_child(uint32_t wide, uint32_t node) {
  const uint32_t k = wide_[wide].children++;
  for (int a = 0; a < 3; ++a) {
    wide_[wide].lo[a][k] = nodes_[node].lo[a];
    wide_[wide].hi[a][k] = nodes_[node].hi[a];
  }
  const bool leaf = nodes_[node].leaf;
  const uint32_t ref = leaf ? nodes_[node].a : fold(node);  // fold may move wide_
  wide_[wide].ref[k] = ref;
  wide_[wide].count[k] = leaf ? nodes_[node].b : 0;
}

// The Wide node of inner binary node `node`, whose children are the node's children's children
// (a leaf child stays itself). Runs after build(), on nodes_.
uint32_t TriangleTree::fold(uint32_t node) {
  const uint32_t self = static_cast<uint32_t>(wide_.size());
  wide_.emplace_back();
  for (uint32_t child : {nodes_[node].a, nodes_[node].b}) {
    if (nodes_[child].leaf) {
      add_child(self, child);
    } else {
      add_child(self, nodes_[child].a);
      add_child(self, nodes_[child].b);
    }
  }
  return self;
}

// The squared distances of `query` to the four child boxes of `node`. A NaN coordinate gives NaN
// distances, which no search takes.
[[gnu::always_inline]] inline void TriangleTree::child_distances(const Wide& node,
                                                                 const Vec3& query, double* out) {
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd();
  __m128d sum01 = zero, sum23 = zero;
  for (int a = 0; a < 3; ++a) {
    const __m128d p = _mm_set1_pd(query[a]);
    // _mm_max_pd(x, y) is y when either is NaN: the NaN goes second.
    const __m128d d01 = _mm_max_pd(zero, _mm_max_pd(_mm_sub_pd(p, _mm_loadu_pd(&node.hi[a][0])),
                                                    _mm_sub_pd(_mm_loadu_pd(&node.lo[a][0]), p)));
    const __m128d d23 = _mm_max_pd(zero, _mm_max_pd(_mm_sub_pd(p, _mm_loadu_pd(&node.hi[a][2])),
                                                    _mm_sub_pd(_mm_loadu_pd(&node.lo[a][2]), p)));
    sum01 = _mm_add_pd(sum01, _mm_mul_pd(d01, d01));
    sum23 = _mm_add_pd(sum23, _mm_mul_pd(d23, d23));
  }
  _mm_storeu_pd(out, sum01);
  _mm_storeu_pd(out + 2, sum23);
#else
  for (int k = 0; k < 4; ++k) out[k] = 0;
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < 4; ++k) {
      const double x = std::max(node.lo[a][k] - query[a], query[a] - node.hi[a][k]);
      const double d = x != x ? x : std::max(x, 0.0);
      out[k] += d * d;
    }
#endif
}

// The innermost test of every search (node and triangle boxes): always inlined.
[[gnu::always_inline]] static inline double box_distance_squared(const Vec3& p, const Vec3& lo,
                                                                 const Vec3& hi) {
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = std::max({lo[k] - p[k], p[k] - hi[k], 0.0});
    sum += d * d;
  }
  return sum;
}

// Branch and bound, nearer children first: `leaf` is called with the slots of every leaf whose
// box lies within `limit` (a squared distance it may lower) and stops the search by returning
// true.
template <typename Leaf>
void TriangleTree::search(const Vec3& query, const double& limit, Leaf&& leaf) const {
  struct Entry {
    uint32_t ref;
    uint32_t count;   // a leaf's triangles; 0: a Wide node
    double distance;  // squared, from the query to the box
  };
  // At most 3 entries a level of the folded tree, + 1: the heuristic splits to depth
  // kMaxSahDepth, the median from there (at most 30 levels more for 2^32 triangles), so the
  // folded tree is at most 35 deep.
  Entry stack[128];
  int top = 0;
  stack[top++] = {0, 0, box_distance_squared(query, root_lo_, root_hi_)};
  while (top > 0) {
    const Entry entry = stack[--top];
    if (entry.distance > limit) continue;
    if (entry.count > 0) {
      if (leaf(entry.ref, entry.count)) return;
      continue;
    }
    const Wide& node = wide_[entry.ref];
    alignas(16) double distance[4];
    child_distances(node, query, distance);
    // The children within reach, farthest first, so that the nearest is searched next.
    Entry near[4];
    int n = 0;
    for (uint32_t k = 0; k < node.children; ++k) {
      if (!(distance[k] <= limit)) continue;
      const Entry e{node.ref[k], node.count[k], distance[k]};
      int i = n++;
      for (; i > 0 && near[i - 1].distance < e.distance; --i) near[i] = near[i - 1];
      near[i] = e;
    }
    for (int i = 0; i < n; ++i) stack[top++] = near[i];
  }
}

SurfaceHit TriangleTree::closest(const Vec3& query, uint32_t hint, double max_distance) const {
  if (wide_.empty() || hint >= slot_of_.size()) return closest(query, max_distance);
  const auto& t = triangles_[slot_of_[hint]];
  const double d = (closest_point_on_triangle(query, t[0], t[1], t[2]) - query).norm();
  // The hint's own distance, a little widened so that the hint is found again however the
  // square root rounded.
  return closest(query, std::min(max_distance, d * (1 + 1e-12)));
}

SurfaceHit TriangleTree::closest(const Vec3& query, double max_distance) const {
  SurfaceHit hit;
  if (wide_.empty()) return hit;
  double best = max_distance * max_distance;
  if (!std::isfinite(best)) best = std::numeric_limits<double>::infinity();
  search(query, best, [&](uint32_t first, uint32_t count) {
    for (uint32_t s = first; s < first + count; ++s) {
      if (box_distance_squared(query, boxes_[s][0], boxes_[s][1]) > best) continue;
      if (plane_bound(query, s) > best) continue;
      const auto& t = triangles_[s];
      const Vec3 q = closest_point_on_triangle(query, t[0], t[1], t[2]);
      const double d = (q - query).squaredNorm();
      // Equally close triangles: the lowest input index, whatever the tree's shape.
      if (d < best || (d == best && (!(hit.distance <= best) || order_[s] < hit.triangle))) {
        best = d;
        hit.triangle = order_[s];
        hit.point = q;
        hit.distance = d;
      }
    }
    return false;
  });
  if (std::isfinite(hit.distance)) hit.distance = std::sqrt(hit.distance);
  return hit;
}

bool TriangleTree::within(const Vec3& query, double distance) const {
  Cursor cursor;
  return within(query, distance, cursor);
}

bool TriangleTree::within(const Vec3& query, double distance, Cursor& cursor) const {
  if (wide_.empty() || !(distance >= 0)) return false;
  const double limit = distance * distance;
  auto near = [&](uint32_t s) {
    if (box_distance_squared(query, boxes_[s][0], boxes_[s][1]) > limit) return false;
    if (plane_bound(query, s) > limit) return false;
    const auto& t = triangles_[s];
    return (closest_point_on_triangle(query, t[0], t[1], t[2]) - query).squaredNorm() <= limit;
  };
  for (uint32_t s : cursor.slots)
    if (s < triangles_.size() && near(s)) return true;
  bool found = false;
  search(query, limit, [&](uint32_t first, uint32_t count) {
    for (uint32_t s = first; s < first + count && !found; ++s) {
      found = near(s);
      if (found) {
        std::copy_backward(cursor.slots.begin(), cursor.slots.end() - 1, cursor.slots.end());
        cursor.slots[0] = s;
      }
    }
    return found;
  });
  return found;
}

Vec3 TriangleTree::normal(uint32_t triangle) const {
  const auto& t = triangles_[slot_of_[triangle]];
  const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

}  // namespace meshlog
