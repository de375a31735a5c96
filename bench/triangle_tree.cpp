// TriangleTree's queries as compare_parts makes them: points sampled on one version of a part,
// asked against the other version's tree — within(reach) through a cursor (overlap, regions),
// closest() from the last hit (ICP) and closest() alone (largest distance) — and the build. The
// two versions are the same bumpy sphere drawn twice with other facets (1,200 and 1,920
// triangles), 0.2% apart, the way a redrawn part is. Best of 5; ns a query.
//
//   bench-triangle_tree
#include "util/triangle_tree.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using meshlog::TriangleTree;
using meshlog::Vec3;
using Clock = std::chrono::steady_clock;

struct Surface {
  std::vector<Vec3> positions;
  std::vector<std::array<uint32_t, 3>> triangles;
};

// A sphere of `rings` x `segments` quads, radius r, with bumps (so the two drawings differ
// by more than their facets).
Surface sphere(int rings, int segments, double r) {
  Surface s;
  for (int i = 0; i <= rings; ++i) {
    const double theta = M_PI * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * M_PI * j / segments;
      const double bump = 1 + 0.05 * std::sin(3 * theta) * std::cos(4 * phi);
      s.positions.push_back(
          r * bump *
          Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)));
    }
  }
  auto at = [segments](int i, int j) { return uint32_t(i * segments + (j % segments)); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      s.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      s.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return s;
}

// Points on the surface in mesh order, a few per triangle.
std::vector<Vec3> samples_of(const Surface& s, int per_triangle) {
  std::vector<Vec3> out;
  for (const auto& t : s.triangles)
    for (int k = 0; k < per_triangle; ++k) {
      const double u = std::fmod(0.5 + 0.7548776662466927 * k, 1.0) * 0.5;
      const double v = std::fmod(0.5 + 0.5698402909980532 * k, 1.0) * 0.5;
      const Vec3 &a = s.positions[t[0]], &b = s.positions[t[1]], &c = s.positions[t[2]];
      out.push_back(a + u * (b - a) + v * (c - a));
    }
  return out;
}

volatile double g_sink = 0;

template <typename Run>
double best_ns(size_t queries, Run&& run) {
  double best = 1e300;
  for (int trial = 0; trial < 5; ++trial) {
    const auto start = Clock::now();
    run();
    const double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
    best = std::min(best, ns / double(queries));
  }
  return best;
}

}  // namespace

int main() {
  const Surface a = sphere(20, 30, 1.0), b = sphere(24, 40, 1.002);
  const std::vector<Vec3> points = samples_of(a, 40);  // 48,000
  const double reach = 0.005, cap = 0.5;
  TriangleTree tree(b.positions, b.triangles);

  const double build_ns =
      best_ns(1,
              [&] {
                for (int k = 0; k < 20; ++k)
                  g_sink = g_sink + double(TriangleTree(b.positions, b.triangles).empty());
              }) /
      20;
  const double within_ns = best_ns(points.size(), [&] {
    TriangleTree::Cursor cursor;
    size_t n = 0;
    for (const Vec3& p : points) n += tree.within(p, reach, cursor);
    g_sink = g_sink + double(n);
  });
  const double within_far_ns = best_ns(points.size(), [&] {
    TriangleTree::Cursor cursor;
    size_t n = 0;
    for (const Vec3& p : points) n += tree.within(Vec3(1.05 * p), reach, cursor);
    g_sink = g_sink + double(n);
  });
  std::vector<uint32_t> hits(points.size(), 0);
  for (size_t i = 0; i < points.size(); ++i) hits[i] = tree.closest(points[i]).triangle;
  const double hinted_ns = best_ns(points.size(), [&] {
    double sum = 0;
    for (size_t i = 0; i < points.size(); ++i)
      sum += tree.closest(points[i], hits[i], cap).distance;
    g_sink = g_sink + sum;
  });
  const double closest_ns = best_ns(points.size(), [&] {
    double sum = 0;
    for (const Vec3& p : points) sum += tree.closest(p, cap).distance;
    g_sink = g_sink + sum;
  });
  std::printf("tree of %zu triangles, %zu queries sampled on the other drawing, best of 5\n",
              b.triangles.size(), points.size());
  std::printf("build                       %9.1f us\n", build_ns / 1000);
  std::printf("within(reach), cursor       %9.1f ns a query\n", within_ns);
  std::printf("within(reach), 5%% off       %9.1f ns a query\n", within_far_ns);
  std::printf("closest from the last hit   %9.1f ns a query\n", hinted_ns);
  std::printf("closest within cap          %9.1f ns a query\n", closest_ns);
}
