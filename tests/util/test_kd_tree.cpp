#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "util/kd_tree.hpp"

using namespace meshlog;

namespace {

// Uniform in [0, 1) from the raw generator output, so the points are the same on every
// standard library (the <random> distributions are not specified bit for bit).
double unit(std::mt19937& rng) {
  return rng() / 4294967296.0;
}

std::vector<double> random_points(uint32_t count, uint32_t dimension, uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<double> points(size_t{count} * dimension);
  for (double& x : points) x = unit(rng);
  return points;
}

// The reference answer: every point, sorted by (distance, index).
std::vector<Neighbor> brute_force(const std::vector<double>& points, uint32_t dimension,
                                  const std::vector<double>& query) {
  std::vector<Neighbor> all;
  for (uint32_t r = 0; r < points.size() / dimension; ++r) {
    double squared = 0;
    for (uint32_t a = 0; a < dimension; ++a) {
      const double d = points[size_t{r} * dimension + a] - query[a];
      squared += d * d;
    }
    all.push_back({r, std::sqrt(squared)});
  }
  std::sort(all.begin(), all.end(), [](const Neighbor& a, const Neighbor& b) {
    return std::pair(a.distance, a.index) < std::pair(b.distance, b.index);
  });
  return all;
}

}  // namespace

TEST_CASE("KdTree::nearest: agrees with brute force on random points", "[util]") {
  // Random points have no distance ties, so the k nearest are unique and comparable exactly.
  for (uint32_t dimension : {1u, 3u, 6u}) {
    const std::vector<double> points = random_points(500, dimension, 7 + dimension);
    const KdTree tree(points, dimension);
    REQUIRE(tree.size() == 500);
    const std::vector<double> queries = random_points(40, dimension, 99);
    for (uint32_t q = 0; q < 40; ++q) {
      const std::vector<double> query(queries.begin() + q * dimension,
                                      queries.begin() + (q + 1) * dimension);
      const std::vector<Neighbor> expected = brute_force(points, dimension, query);
      const std::vector<Neighbor> got = tree.nearest(query, 8);
      REQUIRE(got.size() == 8);
      for (size_t i = 0; i < got.size(); ++i) {
        CHECK(got[i].index == expected[i].index);
        CHECK(got[i].distance == Approx(expected[i].distance));
      }
    }
  }
}

TEST_CASE("KdTree::within: returns exactly the points inside the radius", "[util]") {
  const std::vector<double> points = random_points(800, 3, 3);
  const KdTree tree(points, 3);
  const std::vector<double> query = {0.5, 0.4, 0.6};
  const std::vector<Neighbor> expected = brute_force(points, 3, query);
  const double radius = 0.2;
  const size_t inside = static_cast<size_t>(std::count_if(
      expected.begin(), expected.end(), [&](const Neighbor& n) { return n.distance <= radius; }));
  REQUIRE(inside > 10);  // the fixture must exercise more than a handful
  const std::vector<Neighbor> got = tree.within(query, radius, 100000);
  REQUIRE(got.size() == inside);
  for (size_t i = 0; i < got.size(); ++i) CHECK(got[i].index == expected[i].index);

  // The limit keeps the nearest ones.
  const std::vector<Neighbor> capped = tree.within(query, radius, 5);
  REQUIRE(capped.size() == 5);
  for (size_t i = 0; i < 5; ++i) CHECK(capped[i].index == expected[i].index);

  // k nearest bounded by a radius smaller than the k-th distance returns fewer.
  const std::vector<Neighbor> bounded = tree.nearest(query, 50, expected[2].distance);
  CHECK(bounded.size() == 3);
}

TEST_CASE("KdTree::nearest: a pile of coincident points", "[util]") {
  // 5,000 copies of one point plus one other: a full heap at distance 0 must not make the query
  // walk the whole pile, and every answer is at distance 0.
  std::vector<double> points;
  for (int i = 0; i < 5000; ++i) points.insert(points.end(), {1.0, 2.0});
  points.insert(points.end(), {3.0, 2.0});
  const KdTree tree(points, 2);
  const std::vector<double> query = {1.0, 2.0};
  const std::vector<Neighbor> got = tree.nearest(query, 4);
  REQUIRE(got.size() == 4);
  for (const Neighbor& n : got) {
    CHECK(n.distance == 0);
    CHECK(n.index < 5000);
  }
  const std::vector<double> other = {3.0, 2.1};
  const std::vector<Neighbor> far = tree.nearest(other, 1);
  REQUIRE(far.size() == 1);
  CHECK(far[0].index == 5000);
}

TEST_CASE("KdTree: degenerate inputs give empty or sane answers", "[util]") {
  const KdTree empty;
  const std::vector<double> query1 = {0.0};
  CHECK(empty.nearest(query1, 3).empty());

  const KdTree none(std::vector<double>{}, 3);
  const std::vector<double> query3 = {0.0, 0.0, 0.0};
  CHECK(none.size() == 0);
  CHECK(none.nearest(query3, 3).empty());

  const KdTree one(std::vector<double>{1, 1, 1}, 3);
  CHECK(one.nearest(query3, 0).empty());
  CHECK(one.nearest(query3, 5).size() == 1);
  CHECK(one.within(query3, -1, 5).empty());
  CHECK(one.within(query3, 0.5, 5).empty());
  CHECK(one.within(query3, std::numeric_limits<double>::quiet_NaN(), 5).empty());

  // Non-finite coordinates are stored as 0: the point at (NaN, inf) answers as the origin.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const KdTree odd(std::vector<double>{nan, inf, 5, 5}, 2);
  const std::vector<double> origin = {0.0, 0.0};
  const std::vector<Neighbor> got = odd.nearest(origin, 1);
  REQUIRE(got.size() == 1);
  CHECK(got[0].index == 0);
  CHECK(got[0].distance == 0);
}
