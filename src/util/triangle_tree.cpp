// Based on: Ericson, "Real-Time Collision Detection" (2005), §5.1.5 (closest point on a triangle)
// and §6 (bounding volume hierarchies, top-down median split).
#include "util/triangle_tree.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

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
  build(0, static_cast<uint32_t>(n), centres);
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
}

// Fills the node at the back of nodes_ with slots [begin, end) and returns its index. Runs
// before the triangles are put in slot order: triangles_, boxes_ and centres by input index.
uint32_t TriangleTree::build(uint32_t begin, uint32_t end, std::vector<Vec3>& centres) {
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
  const uint32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](uint32_t a, uint32_t b) { return centres[a][axis] < centres[b][axis]; });
  nodes_.emplace_back();
  const uint32_t left = build(begin, mid, centres);
  nodes_.emplace_back();
  const uint32_t right = build(mid, end, centres);
  nodes_[self].a = left;
  nodes_[self].b = right;
  nodes_[self].lo = nodes_[left].lo.cwiseMin(nodes_[right].lo);
  nodes_[self].hi = nodes_[left].hi.cwiseMax(nodes_[right].hi);
  return self;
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

// Branch and bound, nearer child first: `leaf` is called for every leaf whose box lies within
// `limit` (a squared distance it may lower) and stops the search by returning true.
template <typename Leaf>
void TriangleTree::search(const Vec3& query, const double& limit, Leaf&& leaf) const {
  struct Entry {
    uint32_t node;
    double distance;  // squared, from the query to the node's box
  };
  Entry stack[128];  // holds at most depth + 1 entries: median splits keep it logarithmic
  int top = 0;
  stack[top++] = {0, box_distance_squared(query, nodes_[0].lo, nodes_[0].hi)};
  while (top > 0) {
    const Entry entry = stack[--top];
    if (entry.distance > limit) continue;
    const Node& node = nodes_[entry.node];
    if (node.leaf) {
      if (leaf(node)) return;
      continue;
    }
    Entry a{node.a, box_distance_squared(query, nodes_[node.a].lo, nodes_[node.a].hi)};
    Entry b{node.b, box_distance_squared(query, nodes_[node.b].lo, nodes_[node.b].hi)};
    if (a.distance < b.distance) std::swap(a, b);
    if (a.distance <= limit) stack[top++] = a;  // the farther one, searched last
    if (b.distance <= limit) stack[top++] = b;
  }
}

SurfaceHit TriangleTree::closest(const Vec3& query, uint32_t hint, double max_distance) const {
  if (nodes_.empty() || hint >= slot_of_.size()) return closest(query, max_distance);
  const auto& t = triangles_[slot_of_[hint]];
  const double d = (closest_point_on_triangle(query, t[0], t[1], t[2]) - query).norm();
  // The hint's own distance, a little widened so that the hint is found again however the
  // square root rounded.
  return closest(query, std::min(max_distance, d * (1 + 1e-12)));
}

SurfaceHit TriangleTree::closest(const Vec3& query, double max_distance) const {
  SurfaceHit hit;
  if (nodes_.empty()) return hit;
  double best = max_distance * max_distance;
  if (!std::isfinite(best)) best = std::numeric_limits<double>::infinity();
  search(query, best, [&](const Node& node) {
    for (uint32_t s = node.a; s < node.a + node.b; ++s) {
      if (box_distance_squared(query, boxes_[s][0], boxes_[s][1]) > best) continue;
      const auto& t = triangles_[s];
      const Vec3 q = closest_point_on_triangle(query, t[0], t[1], t[2]);
      const double d = (q - query).squaredNorm();
      if (d <= best) {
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
  if (nodes_.empty() || !(distance >= 0)) return false;
  const double limit = distance * distance;
  auto near = [&](uint32_t s) {
    if (box_distance_squared(query, boxes_[s][0], boxes_[s][1]) > limit) return false;
    const auto& t = triangles_[s];
    return (closest_point_on_triangle(query, t[0], t[1], t[2]) - query).squaredNorm() <= limit;
  };
  for (uint32_t s : cursor.slots)
    if (s < triangles_.size() && near(s)) return true;
  bool found = false;
  search(query, limit, [&](const Node& node) {
    for (uint32_t s = node.a; s < node.a + node.b && !found; ++s) {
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
