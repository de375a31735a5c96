#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <set>

#include "analysis/repeated_copies.hpp"

using meshlog::CopyRow;
using meshlog::repeated_copies;
using meshlog::Vec3;

namespace {

// Every member sits at members[0] + i * step: the promise of CopyRow.
void require_equally_spaced(const std::vector<Vec3>& points, const CopyRow& row, double tol) {
  REQUIRE(row.members.size() >= 3);
  for (size_t i = 0; i < row.members.size(); ++i) {
    const Vec3 expected = points[row.members[0]] + static_cast<double>(i) * row.step;
    REQUIRE((points[row.members[i]] - expected).norm() <= tol);
  }
}

}  // namespace

TEST_CASE("repeated_copies: a row of six is one row in order along its step", "[analysis]") {
  // Six copies 2 apart along x, listed out of order so the seed sits inside the row.
  const std::vector<Vec3> points = {{6, 1, 0}, {0, 1, 0}, {10, 1, 0},
                                    {2, 1, 0}, {8, 1, 0}, {4, 1, 0}};
  const auto rows = repeated_copies(points, 1e-6);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].members == std::vector<uint32_t>{1, 3, 5, 0, 4, 2});
  CHECK((rows[0].step - Vec3(2, 0, 0)).norm() < 1e-12);
  require_equally_spaced(points, rows[0], 1e-9);
}

TEST_CASE("repeated_copies: a point off the line is rejected", "[analysis]") {
  // The last point sits at the 4th multiple along the line but 0.01 beside it: only the
  // parallel (cross-product) check can reject it.
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0.01, 0}};
  const auto rows = repeated_copies(points, 1e-4);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].members == std::vector<uint32_t>{0, 1, 2, 3});
}

TEST_CASE("repeated_copies: spacings 1, 1, 2 leave out the point after the gap", "[analysis]") {
  // 4 is a whole multiple of the spacing, so the modulo check alone would take it; the row must
  // be equally spaced, and 3 is missing.
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {4, 0, 0}};
  const auto rows = repeated_copies(points, 1e-4);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].members == std::vector<uint32_t>{0, 1, 2});
}

TEST_CASE("repeated_copies: a point between multiples is rejected", "[analysis]") {
  // 3.5 is on the line but half a spacing off: the modulo check rejects it.
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3.5, 0, 0}};
  const auto rows = repeated_copies(points, 1e-4);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].members == std::vector<uint32_t>{0, 1, 2});
}

TEST_CASE("repeated_copies: uneven spacing gives no row", "[analysis]") {
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {2.5, 0, 0}, {4.5, 0, 0}};
  CHECK(repeated_copies(points, 1e-4).empty());
}

TEST_CASE("repeated_copies: two interleaved rows with different steps", "[analysis]") {
  // Row A: step 2 along x at y = 0; row B: step 3 at y = 0.5. Listed alternately, and B's first
  // point is A's seed's nearest neighbour, so the first seed vector tried spans both rows and
  // must not consume B's point.
  const std::vector<Vec3> points = {{0, 0, 0},   {1, 0.5, 0}, {2, 0, 0}, {4, 0.5, 0},
                                    {4, 0, 0},   {7, 0.5, 0}, {6, 0, 0}};
  const auto rows = repeated_copies(points, 1e-4);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].members == std::vector<uint32_t>{0, 2, 4, 6});
  CHECK((rows[0].step - Vec3(2, 0, 0)).norm() < 1e-12);
  CHECK(rows[1].members == std::vector<uint32_t>{1, 3, 5});
  CHECK((rows[1].step - Vec3(3, 0, 0)).norm() < 1e-12);
}

TEST_CASE("repeated_copies: a 3x3 grid splits into three disjoint rows", "[analysis]") {
  std::vector<Vec3> points;
  for (int x = 0; x < 3; ++x) {
    for (int y = 0; y < 3; ++y) points.emplace_back(x, y, 5);
  }
  const auto rows = repeated_copies(points, 1e-4);
  REQUIRE(rows.size() == 3);
  std::set<uint32_t> seen;
  for (const CopyRow& row : rows) {
    CHECK(row.members.size() == 3);
    CHECK(row.step.norm() == Approx(1));
    require_equally_spaced(points, row, 1e-9);
    for (uint32_t m : row.members) CHECK(seen.insert(m).second);
  }
  CHECK(seen.size() == 9);
}

TEST_CASE("repeated_copies: noise below the tolerance is accepted, above it rejected",
          "[analysis]") {
  std::vector<Vec3> points;
  for (int i = 0; i < 5; ++i) points.emplace_back(i * 1.5, 0, 0);
  points[3] += Vec3(0, 2e-5, -3e-5);
  CHECK(repeated_copies(points, 1e-4).size() == 1);
  points[3] += Vec3(0, 1e-3, 0);
  const auto rows = repeated_copies(points, 1e-4);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].members == std::vector<uint32_t>{0, 1, 2});
}

TEST_CASE("repeated_copies: degenerate input gives no rows and does not crash", "[analysis]") {
  CHECK(repeated_copies({}, 1e-4).empty());
  CHECK(repeated_copies({{0, 0, 0}, {1, 0, 0}}, 1e-4).empty());
  // Coincident copies define no direction.
  CHECK(repeated_copies(std::vector<Vec3>(5, Vec3(1, 2, 3)), 1e-4).empty());
  // A NaN point is never a member; the row of the others is still found.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto rows = repeated_copies({{0, 0, 0}, {nan, 0, 0}, {1, 0, 0}, {2, 0, 0}}, 1e-4);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].members == std::vector<uint32_t>{0, 2, 3});
  // A zero or negative tolerance asks for exact spacing, which integers have.
  CHECK(repeated_copies({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, 0).size() == 1);
  CHECK(repeated_copies({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, -1).size() == 1);
  // Huge coordinates are clamped into the grid, not overflowed.
  CHECK(repeated_copies({{0, 0, 0}, {1e300, 0, 0}, {2e300, 0, 0}}, 1e-4).size() == 1);
}

TEST_CASE("repeated_copies: the step points along the first positive coordinate", "[analysis]") {
  // The same row seeded from its far end: the orientation does not depend on the seed.
  const std::vector<Vec3> points = {{0, 6, 0}, {0, 4, 0}, {0, 2, 0}};
  const auto rows = repeated_copies(points, 1e-4);
  REQUIRE(rows.size() == 1);
  CHECK((rows[0].step - Vec3(0, 2, 0)).norm() < 1e-12);
  CHECK(rows[0].members == std::vector<uint32_t>{2, 1, 0});
}

TEST_CASE("repeated_copies: only rows through a flagged seed are sought", "[analysis]") {
  // Points 0..2 form a row of old copies; 3..5 a row through which only 4 is new.
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0},
                                    {0, 5, 0}, {2, 5, 0}, {4, 5, 0}};
  const auto rows = repeated_copies(points, 1e-4, {0, 0, 0, 0, 1, 0});
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].members == std::vector<uint32_t>{3, 4, 5});
  CHECK(repeated_copies(points, 1e-4, {0, 0, 0, 0, 0, 0}).empty());
  // A short flag list flags nothing past its end.
  CHECK(repeated_copies(points, 1e-4, {1}).size() == 1);
}
