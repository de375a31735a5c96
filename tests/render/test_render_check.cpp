// render_check_line: the verdict lines of `git meshlog check`, from checks built by hand, so
// each wording is tied to the field that causes it.
#include <catch2/catch.hpp>
#include <string>

#include "render/render_check.hpp"

using namespace meshlog;

namespace {

Keyframe one_part() {
  Keyframe k;
  k.components.resize(1);
  k.components[0].centroid = Vec3(1, 2, 3);
  k.scale = 10;
  return k;
}

PartCheck found(bool identical) {
  PartCheck c;
  c.now = 0;
  c.polygons_before = c.polygons_after = 12;
  c.comparison.identical = identical;
  c.comparison.same_shape = true;
  return c;
}

bool starts(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

}  // namespace

TEST_CASE("render_check_line: unchanged, missing and changed parts", "[render]") {
  const Keyframe k = one_part();
  const SelectedComponent leg{0, 3, "leg"};
  const SelectedComponent unnamed{0, std::nullopt, ""};

  const std::string ok = render_check_line(k, leg, found(true), "abc1234");
  CHECK(starts(ok, "ok: part 3 \"leg\" at ("));
  CHECK(ok.ends_with(" unchanged in abc1234\n"));
  CHECK_FALSE(found(true).changed());

  PartCheck missing;
  CHECK(missing.changed());
  const std::string gone = render_check_line(k, unnamed, missing, "abc1234");
  CHECK(starts(gone, "bad: part at ("));
  CHECK(gone.ends_with(" missing in abc1234\n"));

  PartCheck refined = found(true);
  refined.polygons_after = 20;
  refined.polycount_changed = true;
  CHECK(refined.changed());
  CHECK(render_check_line(k, leg, refined, "abc1234").ends_with(" polycount 12 → 20 in abc1234\n"));

  // Not identical, but within every allowance: still ok.
  PartCheck nudged = found(false);
  CHECK_FALSE(nudged.changed());
  CHECK(starts(render_check_line(k, leg, nudged, "abc1234"), "ok: "));

  PartCheck turned = found(false);
  turned.comparison.degrees = 90;
  CHECK(turned.changed());
  CHECK(render_check_line(k, leg, turned, "abc1234").ends_with(" turned 90° in abc1234\n"));

  PartCheck reshaped = found(false);
  reshaped.comparison.same_shape = false;
  reshaped.comparison.distance = 0.5;
  CHECK(reshaped.changed());
  const std::string line = render_check_line(k, leg, reshaped, "abc1234");
  CHECK(line.find(" reshaped, surface off by up to ") != std::string::npos);
}
