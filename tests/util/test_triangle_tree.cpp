#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "draw_vec3.hpp"
#include "util/triangle_tree.hpp"

using namespace meshlog;

namespace {

// The brute-force answer: the closest point over every triangle.
double brute_distance(const Vec3& q, const std::vector<Vec3>& positions,
                      const std::vector<std::array<uint32_t, 3>>& triangles) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : triangles) {
    const Vec3 p = closest_point_on_triangle(q, positions[t[0]], positions[t[1]], positions[t[2]]);
    best = std::min(best, (p - q).norm());
  }
  return best;
}

struct Soup {
  std::vector<Vec3> positions;
  std::vector<std::array<uint32_t, 3>> triangles;
};

// `count` small triangles scattered over [-1, 1]^3, each on its own corners.
Soup random_soup(std::mt19937& rng, uint32_t count) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Soup soup;
  for (uint32_t f = 0; f < count; ++f) {
    auto draw = [&] { return unit(rng); };
    const Vec3 centre = draw_vec3(draw);
    for (int k = 0; k < 3; ++k) soup.positions.push_back(centre + 0.1 * draw_vec3(draw));
    soup.triangles.push_back({3 * f, 3 * f + 1, 3 * f + 2});
  }
  return soup;
}

}  // namespace

TEST_CASE("closest_point_on_triangle: faces, edges, corners and a degenerate triangle",
          "[util]") {
  const Vec3 a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  CHECK((closest_point_on_triangle(Vec3(0.5, 0.5, 3), a, b, c) - Vec3(0.5, 0.5, 0)).norm() < 1e-12);
  CHECK((closest_point_on_triangle(Vec3(-1, -1, 0), a, b, c) - a).norm() < 1e-12);
  CHECK((closest_point_on_triangle(Vec3(1, -5, 1), a, b, c) - Vec3(1, 0, 0)).norm() < 1e-12);
  CHECK((closest_point_on_triangle(Vec3(2, 2, 0), a, b, c) - Vec3(1, 1, 0)).norm() < 1e-12);
  // Collinear corners: the nearest point of the segment they span.
  CHECK((closest_point_on_triangle(Vec3(1, 1, 0), a, b, Vec3(1, 0, 0)) - Vec3(1, 0, 0)).norm() <
        1e-12);
}

TEST_CASE("TriangleTree: closest and within agree with brute force on a random soup", "[util]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto draw = [&] { return unit(rng); };
  const auto [positions, triangles] = random_soup(rng, 300);
  const TriangleTree tree(positions, triangles);
  for (int i = 0; i < 500; ++i) {
    const Vec3 q = 1.5 * draw_vec3(draw);
    const double truth = brute_distance(q, positions, triangles);
    const SurfaceHit hit = tree.closest(q);
    REQUIRE(hit.distance == Approx(truth).margin(1e-12));
    const auto& t = triangles[hit.triangle];
    CHECK((closest_point_on_triangle(q, positions[t[0]], positions[t[1]], positions[t[2]]) -
           hit.point)
              .norm() < 1e-12);
    // A bound below the answer finds nothing; one at or above it finds the surface.
    CHECK(!std::isfinite(tree.closest(q, 0.99 * truth).distance));
    CHECK(tree.within(q, truth * (1 + 1e-12)));
    CHECK(tree.within(q, 2 * truth + 0.1));
    CHECK(!tree.within(q, 0.99 * truth));
    // Started from any triangle, near or far, the answer is the same; a bound below it still
    // finds nothing.
    for (uint32_t hint : {hit.triangle, uint32_t(i % 300), uint32_t((7 * i + 3) % 300)}) {
      const SurfaceHit hinted = tree.closest(q, hint, std::numeric_limits<double>::infinity());
      CHECK(hinted.distance == Approx(truth).margin(1e-12));
      CHECK(!std::isfinite(tree.closest(q, hint, 0.99 * truth).distance));
    }
  }
  CHECK(!TriangleTree().within(Vec3::Zero(), 1e9));
  CHECK(!std::isfinite(TriangleTree().closest(Vec3::Zero()).distance));
}

TEST_CASE("TriangleTree: within through a cursor gives within's answer, near or far", "[util]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto draw = [&] { return unit(rng); };
  const auto [positions, triangles] = random_soup(rng, 200);
  const TriangleTree tree(positions, triangles);
  // One cursor carried through a walk of nearby queries (the case it is for) and jumps far away,
  // with distances around each query's answer: yes and no both, always the brute-force answer.
  TriangleTree::Cursor cursor;
  Vec3 q = Vec3::Zero();
  size_t yes = 0, no = 0;
  for (int i = 0; i < 2000; ++i) {
    q = i % 50 == 0 ? Vec3(1.5 * draw_vec3(draw)) : Vec3(q + 0.02 * draw_vec3(draw));
    const double truth = brute_distance(q, positions, triangles);
    const double distance = truth * (1 + 0.2 * unit(rng));
    const bool expected = truth <= distance;
    REQUIRE(tree.within(q, distance, cursor) == expected);
    REQUIRE(tree.within(q, distance) == expected);
    (expected ? yes : no) += 1;
  }
  CHECK(yes > 500);
  CHECK(no > 500);
  TriangleTree::Cursor fresh;
  CHECK(!TriangleTree().within(Vec3::Zero(), 1e9, fresh));
}

TEST_CASE("TriangleTree: trees of every small size, degenerate triangles and NaN queries",
          "[util]") {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto draw = [&] { return unit(rng); };
  // From one leaf alone up to nodes of two, three and four children, some levels down.
  for (uint32_t count = 1; count <= 40; ++count) {
    auto [positions, triangles] = random_soup(rng, count);
    // Every fifth triangle degenerate: a point, or three corners on a line (no plane of its own).
    for (uint32_t f = 0; f < count; f += 5) {
      Vec3& b = positions[3 * f + 1];
      Vec3& c = positions[3 * f + 2];
      const Vec3 a = positions[3 * f];
      if (f % 10 == 0) {
        b = a;
        c = a;
      } else {
        c = a + 2 * (b - a);
      }
    }
    const TriangleTree tree(positions, triangles);
    TriangleTree::Cursor cursor;
    for (int i = 0; i < 60; ++i) {
      const Vec3 q = 1.5 * draw_vec3(draw);
      const double truth = brute_distance(q, positions, triangles);
      INFO("triangles " << count << ", query " << i);
      REQUIRE(tree.closest(q).distance == Approx(truth).margin(1e-12));
      CHECK(tree.within(q, truth * (1 + 1e-12), cursor));
      CHECK(!tree.within(q, 0.99 * truth, cursor));
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(!tree.within(Vec3(nan, 0, 0), 1e9));
    CHECK(!std::isfinite(tree.closest(Vec3(0, 0, nan)).distance));
  }
}

TEST_CASE("TriangleTree: of equally close triangles, closest names the lowest index", "[util]") {
  // Every triangle twice (a doubled face, as exporters write), the copy 60 indices later: the
  // closest point is the same on both, and the answer must not depend on which one the tree's
  // shape visits last.
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto draw = [&] { return unit(rng); };
  auto [positions, triangles] = random_soup(rng, 60);
  for (uint32_t f = 0; f < 60; ++f) triangles.push_back(triangles[f]);
  const TriangleTree tree(positions, triangles);
  for (int i = 0; i < 300; ++i) {
    const Vec3 q = 1.5 * draw_vec3(draw);
    const SurfaceHit hit = tree.closest(q);
    REQUIRE(std::isfinite(hit.distance));
    CHECK(hit.triangle < 60);
    CHECK(tree.closest(q, hit.triangle + 60, std::numeric_limits<double>::infinity()).triangle ==
          hit.triangle);
  }
}

TEST_CASE("TriangleTree: soups the split heuristic cannot cut, or would cut one at a time",
          "[util]") {
  // 30 copies of one triangle (every centre the same: the median split takes over), and 600
  // triangles whose centres grow 3-fold each (the heuristic would peel one a level, 600 deep,
  // past the search's stack: from depth 40 on the median splits instead).
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto draw = [&] { return unit(rng); };
  Soup same, comb;
  for (uint32_t f = 0; f < 30; ++f) {
    for (const Vec3& p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}) same.positions.push_back(p);
    same.triangles.push_back({3 * f, 3 * f + 1, 3 * f + 2});
  }
  double x = 1;
  for (uint32_t f = 0; f < 600; ++f, x *= 3) {
    for (const Vec3& p : {Vec3(x, 0, 0), Vec3(x, 1, 0), Vec3(x, 0, 1)}) comb.positions.push_back(p);
    comb.triangles.push_back({3 * f, 3 * f + 1, 3 * f + 2});
  }
  for (const Soup* soup : {&same, &comb}) {
    const TriangleTree tree(soup->positions, soup->triangles);
    for (int i = 0; i < 200; ++i) {
      const Vec3& corner = soup->positions[3 * (i % soup->triangles.size())];
      const Vec3 q = corner + Vec3(draw(), draw(), draw());
      const double truth = brute_distance(q, soup->positions, soup->triangles);
      REQUIRE(tree.closest(q).distance == Approx(truth).margin(1e-12));
      CHECK(tree.within(q, truth * (1 + 1e-12)));
      // Far out on the comb the query's offset along x rounds away: it may lie on a triangle.
      if (truth > 0) CHECK(!tree.within(q, 0.99 * truth));
    }
    if (soup == &same) CHECK(tree.closest(Vec3(0.2, 0.2, 1)).triangle == 0);
  }
}
