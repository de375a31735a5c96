// describe_step: the text of one step, built from hand-made events whose lines are known.
#include <catch2/catch.hpp>

#include <map>

#include "render/render_log.hpp"

using namespace meshlog;

namespace {

Timeline links(int count) {
  Timeline t;
  for (int k = 0; k < count; ++k) {
    Flow f;
    f.id = static_cast<uint32_t>(k + 1);
    f.group = f.id;
    f.name = k < 3 ? "link" : "plate";
    t.flows.push_back(f);
    Event e;
    e.frame = 1;
    e.flow = f.id;
    e.op = Op::rotated;
    e.rotation_axis = Vec3::UnitZ();
    e.rotation_degrees = 90;
    t.events.push_back(e);
  }
  return t;
}

std::map<uint32_t, std::vector<const Event*>> by_flow(const Timeline& t) {
  std::map<uint32_t, std::vector<const Event*>> out;
  for (const Event& e : t.events) out[e.flow].push_back(&e);
  return out;
}

}  // namespace

TEST_CASE("describe_step: equal ops of equally named parts fold into one line", "[render]") {
  const Timeline t = links(4);  // three "link"s and one "plate", all turned 90° about z
  const std::vector<std::string> lines = describe_step(t, by_flow(t), 10, Style{});
  REQUIRE(lines.size() == 2);
  CHECK(lines[0] == "↻ 3 × \"link\" (parts 1, 2, 3) turned 90° about z");
  CHECK(lines[1] == "↻ part 4 \"plate\" turned 90° about z");
}

TEST_CASE("describe_step: a different op keeps a part on its own line", "[render]") {
  Timeline t = links(3);
  t.events[1].rotation_degrees = 180;
  t.events[2].rotation_axis = -Vec3::UnitX();
  const std::vector<std::string> lines = describe_step(t, by_flow(t), 10, Style{});
  REQUIRE(lines.size() == 3);
  CHECK(lines[0] == "↻ part 1 \"link\" turned 90° about z");
  CHECK(lines[1] == "↻ part 2 \"link\" turned 180° about z");
  CHECK(lines[2] == "↻ part 3 \"link\" turned 90° about −x");
}

TEST_CASE("describe_step: the model's own transform is one line before the parts", "[render]") {
  Timeline t;
  Event e;
  e.frame = 1;
  e.flow = 0;
  e.op = Op::model_transformed;
  e.transform.scale = 0.927;
  t.events.push_back(e);
  const std::vector<std::string> lines = describe_step(t, by_flow(t), 10, Style{});
  REQUIRE(lines.size() == 1);
  CHECK(lines[0] == "⟲ model scaled ×0.927; parts compared after it");
}

namespace {

// Three "bottle"s that shrank alike, each changed in one region at its own place: `region`
// (before, after sizes and the region's box relative to each bottle) decides whether the
// region says anything the size line does not.
Timeline bottles(const Vec3& region_size) {
  Timeline t;
  for (int k = 0; k < 3; ++k) {
    Flow f;
    f.id = static_cast<uint32_t>(k + 1);
    f.name = "bottle";
    t.flows.push_back(f);
    Event e;
    e.frame = 1;
    e.flow = f.id;
    e.op = Op::size_decreased;
    e.size = {Vec3(0.151, 0.1507, 0.4835), Vec3(0.1412, 0.1412, 0.4895)};
    Region r;
    r.box_min = Vec3(0.25 * k, 0, 0);
    r.box_max = r.box_min + region_size;
    r.centroid = (r.box_min + r.box_max) / 2;
    r.area_added = 0.18;
    r.area_removed = 0.193;
    r.max_deviation = 0.0057;
    e.regions = {r};
    t.events.push_back(e);
  }
  return t;
}

}  // namespace

TEST_CASE("describe_step: a region as large as the old and new boxes together is no place",
          "[render]") {
  // Redrawn all over, slimmer and taller: the changed surface is all of both boxes, which the
  // size line already gives, so no region line, and the three fold into one line.
  const Timeline t = bottles(Vec3(0.151, 0.1507, 0.4895));
  const std::vector<std::string> lines = describe_step(t, by_flow(t), 1, Style{});
  REQUIRE(lines.size() == 1);
  CHECK(lines[0] ==
        "⤡ 3 × \"bottle\" (parts 1, 2, 3) shrank 0.151 × 0.1507 × 0.4835 → 0.1412 × 0.1412 × "
        "0.4895, −0.0098 in x, −0.0095 in y, +0.006 in z");
}

TEST_CASE("describe_step: a region smaller than the part names its place on the part's line",
          "[render]") {
  const Timeline t = bottles(Vec3(0.151, 0.1507, 0.2));
  const std::vector<std::string> lines = describe_step(t, by_flow(t), 1, Style{});
  REQUIRE(lines.size() == 6);
  CHECK(lines[0].rfind("⤡ part 1 \"bottle\" shrank", 0) == 0);
  CHECK(lines[1].find("changed near (0.0755, 0.0754, 0.1): 0.151 × 0.1507 × 0.2") !=
        std::string::npos);
  CHECK(lines[3].find("changed near (0.3255, 0.0754, 0.1)") != std::string::npos);
}
