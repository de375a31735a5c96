// check_part: one part of a known-good version against its part in the version under test, on
// the table model whose edits are known (table_model).
#include <catch2/catch.hpp>
#include <string>

#include "history/check_part.hpp"
#include "history/select_part.hpp"
#include "support/report_of.hpp"
#include "support/table_model.hpp"

using namespace meshlog;

namespace {

// The first component of `k` named `name`.
uint32_t named(const Keyframe& k, const std::string& name) {
  for (size_t c = 0; c < k.components.size(); ++c) {
    const int32_t n = k.components[c].name;
    if (n >= 0 && k.names[size_t(n)] == name) return uint32_t(c);
  }
  FAIL("no part named " << name);
  return 0;
}

Report two_versions(const test::TableEdits& tested) {
  Report report = test::report_of({{"good.obj", test::table_obj()},
                                   {"tested.obj", test::table_obj(tested)}});
  REQUIRE(report.keyframes.size() == 2);
  return report;
}

}  // namespace

TEST_CASE("check_part: a part nothing touched is found and within every allowance", "[history]") {
  // The lamp is new; the top is the same triangles in both versions.
  Report report = two_versions({.lamp = true});
  const PartCheck check = check_part(report, named(report.keyframes[0], "top"), 1e-4, 0);
  REQUIRE(check.now);
  CHECK(report.keyframes[1].names[size_t(report.keyframes[1].components[*check.now].name)] ==
        "top");
  CHECK(check.comparison.identical);
  CHECK_FALSE(check.polycount_changed);
  CHECK_FALSE(check.moved);
  CHECK_FALSE(check.resized);
}

TEST_CASE("check_part: a lifted top is moved, up, and keeps its shape", "[history]") {
  Report report = two_versions({.top_lift = 0.3});
  const PartCheck check = check_part(report, named(report.keyframes[0], "top"), 1e-4, 0);
  REQUIRE(check.now);
  CHECK(check.moved);
  CHECK(check.comparison.translation.z() > 0);
  CHECK(check.comparison.same_shape);
  CHECK_FALSE(check.resized);
  CHECK_FALSE(check.polycount_changed);
  // A tolerance larger than the model forgives the move.
  CHECK_FALSE(check_part(report, named(report.keyframes[0], "top"), 10, 0).moved);
}

TEST_CASE("check_part: a refined top changes the polygon count past the allowed one",
          "[history]") {
  Report report = two_versions({.refine_top = true});
  const uint32_t top = named(report.keyframes[0], "top");
  const PartCheck check = check_part(report, top, 1e-4, 0);
  REQUIRE(check.now);
  CHECK(check.polycount_changed);
  CHECK(check.polygons_after > check.polygons_before);
  const uint64_t added = check.polygons_after - check.polygons_before;
  CHECK_FALSE(check_part(report, top, 1e-4, added).polycount_changed);
  CHECK(check_part(report, top, 1e-4, added - 1).polycount_changed);
}

TEST_CASE("check_part: the dropped leg is missing in the tested version", "[history]") {
  Report report = two_versions({.drop_leg = true});
  const int64_t leg = nearest_part(report.keyframes[0], Vec3(0.9, 0.4, 0.5));
  REQUIRE(leg >= 0);
  CHECK_FALSE(check_part(report, uint32_t(leg), 1e-4, 0).now);
}
