#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <random>

#include "analysis/weld_positions.hpp"
#include "support/mesh_builders.hpp"
#include "util/parallel.hpp"

using namespace meshlog;

TEST_CASE("weld_positions: a soup cube welds back to its 8 corners", "[analysis]") {
  // An STL cube stores 3 fresh vertices per triangle: 36 positions for 8 distinct corners.
  const Mesh cube = test::soup(test::unit_cube());
  REQUIRE(cube.positions.size() == 36);
  const Weld weld = weld_positions(cube.positions);
  CHECK(weld.positions.size() == 8);
  REQUIRE(weld.remap.size() == 36);
  for (size_t i = 0; i < cube.positions.size(); ++i) {
    REQUIRE(weld.remap[i] < weld.positions.size());
    CHECK(weld.positions[weld.remap[i]] == cube.positions[i]);
  }
  // First occurrence order: the first position keeps index 0.
  CHECK(weld.remap[0] == 0);
}

TEST_CASE("weld_positions: -0.0 and 0.0 are the same position", "[analysis]") {
  const std::vector<Vec3> points = {{0.0, 1, 2}, {-0.0, 1, 2}, {0.0, -0.0, 0.0}, {-0.0, 0.0, -0.0}};
  const Weld weld = weld_positions(points);
  CHECK(weld.positions.size() == 2);
  CHECK(weld.remap[0] == weld.remap[1]);
  CHECK(weld.remap[2] == weld.remap[3]);
  CHECK(weld.remap[0] != weld.remap[2]);
}

TEST_CASE("weld_positions: near-equal positions stay apart", "[analysis]") {
  // Welding is exact on purpose: one ulp apart is a different point.
  const std::vector<Vec3> points = {{1, 1, 1}, {std::nextafter(1.0, 2.0), 1, 1}, {1, 1, 1}};
  const Weld weld = weld_positions(points);
  CHECK(weld.positions.size() == 2);
  CHECK(weld.remap == std::vector<uint32_t>{0, 1, 0});
}

TEST_CASE("weld_positions: no positions give an empty weld", "[analysis]") {
  const Weld weld = weld_positions(std::vector<Vec3>{});
  CHECK(weld.positions.empty());
  CHECK(weld.remap.empty());
}

TEST_CASE("weld_positions: many distinct positions all survive", "[analysis]") {
  // A grid of 101 x 101 distinct points, then the same again: the table must grow past its
  // initial size and still map each copy to its first occurrence.
  std::vector<Vec3> points;
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i <= 100; ++i)
      for (int j = 0; j <= 100; ++j) points.emplace_back(i * 0.1, j * 0.1, 0);
  const Weld weld = weld_positions(points);
  CHECK(weld.positions.size() == 101 * 101);
  for (size_t i = 0; i < 101 * 101; ++i) CHECK(weld.remap[i + 101 * 101] == weld.remap[i]);
}

TEST_CASE("weld_positions: distinct positions are their own weld, nothing copied", "[analysis]") {
  // An indexed file shares its vertices already: every position is a first occurrence, so the
  // weld says so instead of copying them, whatever the table was sized for.
  std::vector<Vec3> points;
  for (int i = 0; i <= 100; ++i)
    for (int j = 0; j <= 100; ++j) points.emplace_back(i * 0.1, j * 0.1, 0);
  for (size_t expected : {size_t{0}, size_t{10}, points.size()}) {
    const Weld weld = weld_positions(points, expected);
    CHECK(weld.unchanged);
    CHECK(weld.remap.empty());
    CHECK(weld.positions.empty());
  }
}

TEST_CASE("weld_positions: the size hint does not change the weld", "[analysis]") {
  // One repeat among many distinct points (an OBJ listing a vertex twice): with the table sized
  // too small, exactly or too large, the repeat maps to its first occurrence and the rest keep
  // their order.
  std::vector<Vec3> points;
  for (int i = 0; i < 5000; ++i) points.emplace_back(i, -i, 0.5 * i);
  points.insert(points.begin() + 3000, points[17]);
  for (size_t expected : {size_t{0}, size_t{100}, size_t{5000}, size_t{1 << 20}}) {
    const Weld weld = weld_positions(points, expected);
    REQUIRE(!weld.unchanged);
    REQUIRE(weld.positions.size() == 5000);
    CHECK(weld.remap[3000] == 17);
    CHECK(weld.remap[2999] == 2999);
    CHECK(weld.remap[3001] == 3000);
    CHECK(weld.positions[4999] == points.back());
  }
}

namespace {

// The weld by definition: each position numbered by its key's first occurrence (a std::map over
// bit patterns, -0.0 as 0.0).
std::vector<uint32_t> reference_weld(const std::vector<Vec3>& points) {
  std::map<std::array<double, 3>, uint32_t> number;
  std::vector<uint32_t> remap;
  for (const Vec3& p : points) {
    const std::array<double, 3> key = {p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};
    remap.push_back(number.emplace(key, uint32_t(number.size())).first->second);
  }
  return remap;
}

// The first index where two numberings differ, or -1 (Catch would print whole vectors).
long first_difference(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  if (a.size() != b.size()) return 0;
  const auto at = std::mismatch(a.begin(), a.end(), b.begin());
  return at.first == a.end() ? -1 : long(at.first - a.begin());
}

}  // namespace

TEST_CASE("weld_positions: a big soup welds as one table would, on any number of threads",
          "[analysis]") {
  // Past 2^18 positions the weld is partitioned by hash; the numbering must still be that of
  // first occurrence in the file. A shuffled soup of a 300 x 300 grid: every point 2-6 times,
  // copies far apart in the file, some written as -0.0.
  std::vector<Vec3> points;
  std::mt19937 random(7);
  for (int i = 0; i < 300; ++i)
    for (int j = 0; j < 300; ++j)
      for (int copies = 2 + int(random() % 5); copies > 0; --copies)
        points.emplace_back(i == 0 && copies % 2 ? -0.0 : i * 0.25, j * 0.5, 1);
  std::shuffle(points.begin(), points.end(), random);
  REQUIRE(points.size() > (size_t{1} << 18));
  const std::vector<uint32_t> expected = reference_weld(points);
  for (size_t threads : {size_t{1}, size_t{2}, size_t{5}}) {
    set_max_threads(threads);
    for (size_t hint : {size_t{0}, points.size() / 4, points.size()}) {
      const Weld weld = weld_positions(points, hint);
      REQUIRE(!weld.unchanged);
      CHECK(weld.positions.size() == 300 * 300);
      CHECK(first_difference(weld.remap, expected) == -1);
    }
  }
  set_max_threads(0);
}

TEST_CASE("weld_positions: a big indexed mesh with one repeat", "[analysis]") {
  // 300k distinct points: their own weld; with one of them repeated at the end, that one maps to
  // its first occurrence.
  std::vector<Vec3> points;
  for (int i = 0; i < 300000; ++i) points.emplace_back(i, 0.5 * i, -i);
  for (size_t threads : {size_t{1}, size_t{2}}) {
    set_max_threads(threads);
    CHECK(weld_positions(points, points.size()).unchanged);
    std::vector<Vec3> repeated = points;
    repeated.push_back(points[123456]);
    const Weld weld = weld_positions(repeated, repeated.size());
    REQUIRE(!weld.unchanged);
    CHECK(first_difference(weld.remap, reference_weld(repeated)) == -1);
  }
  set_max_threads(0);
}
