// Timelines here are built by hand (components with their boxes, flows with their (frame,
// component) lists), so every expected event is known by construction and the tests do not
// depend on make_keyframe or correspond.
#include <algorithm>
#include <catch2/catch.hpp>
#include <tuple>
#include <utility>

#include "analysis/detect_operations.hpp"

using namespace meshlog;

namespace {

// A part described directly by its box: centred at `centroid`, axis aligned.
Component part(Vec3 centroid, Vec3 extents = {2, 1, 1}, uint32_t polygons = 12,
               uint32_t group = 0) {
  Component c;
  c.polygons = polygons;
  c.centroid = centroid;
  c.box_center = centroid;
  c.extents = extents;
  c.volume = extents.prod();
  c.area = 2 * (extents.x() * extents.y() + extents.y() * extents.z() +
                extents.x() * extents.z());
  c.group = group;
  return c;
}

// A keyframe of the given parts; scale 10 makes epsilon * scale = 1e-4 with default options.
Keyframe frame(std::vector<Component> parts, double scale = 10) {
  Keyframe k;
  for (const Component& c : parts) {
    k.polygons += c.polygons;
    k.groups = std::max(k.groups, c.group + 1);
  }
  k.components = std::move(parts);
  k.scale = scale;
  return k;
}

using Entries = std::vector<std::pair<uint32_t, uint32_t>>;

// Flows numbered 1.. in the given order, as build_flows would hand them over.
Timeline flows(const std::vector<Keyframe>& frames, const std::vector<Entries>& rows) {
  Timeline t;
  t.flow_of.resize(frames.size());
  for (size_t j = 0; j < frames.size(); ++j) t.flow_of[j].assign(frames[j].components.size(), 0);
  for (size_t k = 0; k < rows.size(); ++k) {
    Flow f;
    f.id = static_cast<uint32_t>(k + 1);
    f.group = f.id;
    f.components = rows[k];
    for (auto [j, c] : rows[k]) t.flow_of[j][c] = f.id;
    t.flows.push_back(f);
  }
  return t;
}

Timeline run(const std::vector<Keyframe>& frames, const std::vector<Entries>& rows) {
  Timeline t = flows(frames, rows);
  detect_operations(frames, t);
  return t;
}

std::vector<Event> find(const Timeline& t, uint32_t frame, uint32_t flow, Op op) {
  std::vector<Event> out;
  for (const Event& e : t.events) {
    if (e.frame == frame && e.flow == flow && e.op == op) out.push_back(e);
  }
  return out;
}

size_t count(const Timeline& t, Op op) {
  return static_cast<size_t>(
      std::count_if(t.events.begin(), t.events.end(), [op](const Event& e) { return e.op == op; }));
}

bool near(const Vec3& a, const Vec3& b) { return (a - b).norm() < 1e-9; }

}  // namespace

TEST_CASE("detect_operations: an unchanged part has no events", "[analysis]") {
  const std::vector<Keyframe> frames = {frame({part({0, 0, 0})}), frame({part({0, 0, 0})})};
  CHECK(run(frames, {{{0, 0}, {1, 0}}}).events.empty());
}

TEST_CASE("detect_operations: parts of the first frame are not added", "[analysis]") {
  // Two different parts from the start, and one that appears in frame 1.
  const std::vector<Keyframe> frames = {
      frame({part({0, 0, 0}), part({5, 0, 0}, {1, 1, 1}, 12, 1)}),
      frame({part({0, 0, 0}), part({5, 0, 0}, {1, 1, 1}, 12, 1),
             part({0, 5, 0}, {3, 2, 1}, 40, 2)})};
  const Timeline t = run(frames, {{{0, 0}, {1, 0}}, {{0, 1}, {1, 1}}, {{1, 2}}});
  REQUIRE(t.events.size() == 1);
  CHECK(t.events[0].op == Op::added);
  CHECK(t.events[0].flow == 3);
  CHECK(t.events[0].frame == 1);
  CHECK(near(t.events[0].centroid, {0, 5, 0}));
}

TEST_CASE("detect_operations: deleted is at the first frame without, centroid from before",
          "[analysis]") {
  // Flow 2 moves in frame 1 and is gone in frame 2: the centroid is its last known place.
  const std::vector<Keyframe> frames = {
      frame({part({0, 0, 0}), part({5, 0, 0}, {1, 1, 1}, 12, 1)}),
      frame({part({0, 0, 0}), part({6, 0, 0}, {1, 1, 1}, 12, 1)}), frame({part({0, 0, 0})})};
  const Timeline t = run(frames, {{{0, 0}, {1, 0}, {2, 0}}, {{0, 1}, {1, 1}}});
  const auto deleted = find(t, 2, 2, Op::deleted);
  REQUIRE(deleted.size() == 1);
  CHECK(near(deleted[0].centroid, {6, 0, 0}));
  CHECK(count(t, Op::deleted) == 1);
  // A part present in the last frame is never deleted.
  CHECK(find(t, 2, 1, Op::deleted).empty());
}

TEST_CASE("detect_operations: a flow with a gap is not deleted and compares across the gap",
          "[analysis]") {
  // Flow 2 is hidden in frame 1 and comes back refined in frame 2.
  const std::vector<Keyframe> frames = {
      frame({part({0, 0, 0}), part({5, 0, 0}, {1, 1, 1}, 12, 1)}), frame({part({0, 0, 0})}),
      frame({part({0, 0, 0}), part({5, 0, 0}, {1, 1, 1}, 48, 1)})};
  const Timeline t = run(frames, {{{0, 0}, {1, 0}, {2, 0}}, {{0, 1}, {2, 1}}});
  CHECK(count(t, Op::deleted) == 0);
  CHECK(count(t, Op::added) == 0);
  const auto refined = find(t, 2, 2, Op::polycount_increased);
  REQUIRE(refined.size() == 1);
  CHECK(refined[0].polygons == std::array<uint32_t, 2>{12, 48});
  CHECK(t.events.size() == 1);
}

TEST_CASE("detect_operations: polycount increase and decrease", "[analysis]") {
  const std::vector<Keyframe> frames = {frame({part({0, 0, 0}, {2, 1, 1}, 12)}),
                                        frame({part({0, 0, 0}, {2, 1, 1}, 20)}),
                                        frame({part({0, 0, 0}, {2, 1, 1}, 8)})};
  const Timeline t = run(frames, {{{0, 0}, {1, 0}, {2, 0}}});
  REQUIRE(t.events.size() == 2);
  CHECK(t.events[0].op == Op::polycount_increased);
  CHECK(t.events[0].polygons == std::array<uint32_t, 2>{12, 20});
  CHECK(t.events[1].op == Op::polycount_decreased);
  CHECK(t.events[1].frame == 2);
  CHECK(t.events[1].polygons == std::array<uint32_t, 2>{20, 8});
}

TEST_CASE("detect_operations: size increase and decrease by volume, about the centre",
          "[analysis]") {
  // Resized about its centre: the centroid stays, so there is no translation.
  const std::vector<Keyframe> frames = {frame({part({1, 1, 1}, {2, 1, 1})}),
                                        frame({part({1, 1, 1}, {3, 1, 1})}),
                                        frame({part({1, 1, 1}, {3, 0.5, 1})})};
  const Timeline t = run(frames, {{{0, 0}, {1, 0}, {2, 0}}});
  REQUIRE(t.events.size() == 2);
  CHECK(t.events[0].op == Op::size_increased);
  CHECK(t.events[0].volume[0] == Approx(2));
  CHECK(t.events[0].volume[1] == Approx(3));
  CHECK(t.events[1].op == Op::size_decreased);
  CHECK(t.events[1].volume[1] == Approx(1.5));
}

TEST_CASE("detect_operations: a size change below the tolerance is no change", "[analysis]") {
  // 1e-5 relative is far below size_tolerance (1e-3): export noise, not an edit.
  const std::vector<Keyframe> frames = {frame({part({0, 0, 0}, {2, 1, 1})}),
                                        frame({part({0, 0, 0}, {2.00002, 1, 1})})};
  CHECK(run(frames, {{{0, 0}, {1, 0}}}).events.empty());
}

TEST_CASE("detect_operations: flat and linear parts compare by area and length", "[analysis]") {
  // Volume is 0 before and after; the area of the plane and the length of the line decide.
  const std::vector<Keyframe> frames = {
      frame({part({0, 0, 0}, {2, 1, 0}, 2), part({5, 0, 0}, {4, 0, 0}, 2, 1)}),
      frame({part({0, 0, 0}, {3, 1, 0}, 2), part({5, 0, 0}, {2, 0, 0}, 2, 1)})};
  const Timeline t = run(frames, {{{0, 0}, {1, 0}}, {{0, 1}, {1, 1}}});
  CHECK(find(t, 1, 1, Op::size_increased).size() == 1);
  CHECK(find(t, 1, 2, Op::size_decreased).size() == 1);
  CHECK(t.events.size() == 2);
}

TEST_CASE("detect_operations: translation of an existing part", "[analysis]") {
  // Frame 2 moves it by less than epsilon * scale (1e-4): not a translation.
  const std::vector<Keyframe> frames = {frame({part({0, 0, 0})}), frame({part({1, -2, 0.5})}),
                                        frame({part({1.00001, -2, 0.5})})};
  const Timeline t = run(frames, {{{0, 0}, {1, 0}, {2, 0}}});
  REQUIRE(t.events.size() == 1);
  CHECK(t.events[0].op == Op::translated);
  CHECK(near(t.events[0].translation, {1, -2, 0.5}));
  CHECK(t.events[0].template_flow == -1);
}

TEST_CASE("detect_operations: moved and resized in one step", "[analysis]") {
  const std::vector<Keyframe> frames = {frame({part({0, 0, 0}, {2, 1, 1})}),
                                        frame({part({0, 3, 0}, {2, 2, 1})})};
  const Timeline t = run(frames, {{{0, 0}, {1, 0}}});
  REQUIRE(t.events.size() == 2);
  // Sorted by op enum order within the same frame and flow.
  CHECK(t.events[0].op == Op::translated);
  CHECK(near(t.events[0].translation, {0, 3, 0}));
  CHECK(t.events[1].op == Op::size_increased);
}

TEST_CASE("detect_operations: refined and moved in one step; refined alone does not move",
          "[analysis]") {
  // Refining keeps the box and the area-weighted centroid: only polycount changes in frame 1.
  const std::vector<Keyframe> frames = {frame({part({0, 0, 0}, {2, 1, 1}, 12)}),
                                        frame({part({0, 0, 0}, {2, 1, 1}, 48)}),
                                        frame({part({1, 0, 0}, {2, 1, 1}, 192)})};
  const Timeline t = run(frames, {{{0, 0}, {1, 0}, {2, 0}}});
  REQUIRE(t.events.size() == 3);
  CHECK(t.events[0].frame == 1);
  CHECK(t.events[0].op == Op::polycount_increased);
  CHECK(find(t, 2, 1, Op::translated).size() == 1);
  CHECK(find(t, 2, 1, Op::polycount_increased).size() == 1);
}

TEST_CASE("detect_operations: a duplicate names its template and its translation", "[analysis]") {
  const std::vector<Keyframe> frames = {frame({part({0, 0, 0})}),
                                        frame({part({0, 0, 0}), part({3, 0, 1})})};
  const Timeline t = run(frames, {{{0, 0}, {1, 0}}, {{1, 1}}});
  CHECK(count(t, Op::added) == 0);
  const auto dup = find(t, 1, 2, Op::duplicated);
  REQUIRE(dup.size() == 1);
  CHECK(dup[0].template_flow == 1);
  CHECK(near(dup[0].centroid, {3, 0, 1}));
  const auto moved = find(t, 1, 2, Op::translated);
  REQUIRE(moved.size() == 1);
  CHECK(near(moved[0].translation, {3, 0, 1}));
  CHECK(moved[0].template_flow == 1);
  CHECK(t.flows[1].group == 1);
  CHECK(t.flows[0].group == 1);
  CHECK(t.events.size() == 2);
}

TEST_CASE("detect_operations: of four equal legs the nearest is the template", "[analysis]") {
  // Four legs from frame 0 (equal lifetimes); the copy in frame 1 sits beside the third.
  const std::vector<Vec3> legs = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  std::vector<Component> first;
  for (const Vec3& p : legs) first.push_back(part(p, {1, 0.2, 0.2}));
  std::vector<Component> second = first;
  second.push_back(part({1.5, 1, 0}, {1, 0.2, 0.2}));
  const std::vector<Keyframe> frames = {frame(first), frame(second)};
  const Timeline t =
      run(frames, {{{0, 0}, {1, 0}}, {{0, 1}, {1, 1}}, {{0, 2}, {1, 2}}, {{0, 3}, {1, 3}}, {{1, 4}}});
  const auto dup = find(t, 1, 5, Op::duplicated);
  REQUIRE(dup.size() == 1);
  CHECK(dup[0].template_flow == 3);
  CHECK(t.flows[4].group == 3);
  const auto moved = find(t, 1, 5, Op::translated);
  REQUIRE(moved.size() == 1);
  CHECK(near(moved[0].translation, {0.5, 0, 0}));
}

TEST_CASE("detect_operations: the longest-lived member is the template before the nearest",
          "[analysis]") {
  // Flow 1 exists since frame 0, flow 2 since frame 1 (itself a copy of 1). The copy in frame 2
  // sits next to flow 2, but flow 1 has lived longer.
  const std::vector<Keyframe> frames = {
      frame({part({0, 0, 0})}), frame({part({0, 0, 0}), part({5, 0, 0})}),
      frame({part({0, 0, 0}), part({5, 0, 0}), part({5.5, 0, 0})})};
  const Timeline t = run(frames, {{{0, 0}, {1, 0}, {2, 0}}, {{1, 1}, {2, 1}}, {{2, 2}}});
  const auto dup = find(t, 2, 3, Op::duplicated);
  REQUIRE(dup.size() == 1);
  CHECK(dup[0].template_flow == 1);
  CHECK(near(find(t, 2, 3, Op::translated).at(0).translation, {5.5, 0, 0}));
}

TEST_CASE("detect_operations: two new parts of a new group are both added", "[analysis]") {
  // Neither existed before, so neither can be the source of the other.
  const std::vector<Keyframe> frames = {frame({part({0, 0, 0})}),
                                        frame({part({0, 0, 0}), part({3, 0, 0}, {1, 1, 1}, 6, 1),
                                               part({6, 0, 0}, {1, 1, 1}, 6, 1)})};
  const Timeline t = run(frames, {{{0, 0}, {1, 0}}, {{1, 1}}, {{1, 2}}});
  CHECK(find(t, 1, 2, Op::added).size() == 1);
  CHECK(find(t, 1, 3, Op::added).size() == 1);
  CHECK(count(t, Op::duplicated) == 0);
}

TEST_CASE("detect_operations: copies in a row from the template are repeated copies",
          "[analysis]") {
  // Template at x = 0, three copies 2 apart; then the same seen from the other end.
  for (double sign : {1.0, -1.0}) {
    std::vector<Component> second = {part({0, 0, 0})};
    for (int i = 1; i <= 3; ++i) second.push_back(part({sign * 2 * i, 0, 0}));
    const std::vector<Keyframe> frames = {frame({part({0, 0, 0})}), frame(second)};
    const Timeline t =
        run(frames, {{{0, 0}, {1, 0}}, {{1, 1}}, {{1, 2}}, {{1, 3}}});
    REQUIRE(count(t, Op::repeated_copy) == 3);
    for (uint32_t flow = 2; flow <= 4; ++flow) {
      const auto copy = find(t, 1, flow, Op::repeated_copy);
      REQUIRE(copy.size() == 1);
      CHECK(copy[0].template_flow == 1);
      CHECK(copy[0].multiple == static_cast<int32_t>(flow - 1));
      CHECK(near(copy[0].step, {sign * 2, 0, 0}));
      // A repeated copy keeps its duplication and translation.
      CHECK(find(t, 1, flow, Op::duplicated).size() == 1);
      CHECK(near(find(t, 1, flow, Op::translated).at(0).translation,
                 {sign * 2 * (flow - 1.0), 0, 0}));
    }
  }
}

TEST_CASE("detect_operations: unevenly placed copies are not repeated copies", "[analysis]") {
  const std::vector<Keyframe> frames = {
      frame({part({0, 0, 0})}),
      frame({part({0, 0, 0}), part({2, 0, 0}), part({5, 0, 0}), part({6, 3, 0})})};
  const Timeline t = run(frames, {{{0, 0}, {1, 0}}, {{1, 1}}, {{1, 2}}, {{1, 3}}});
  CHECK(count(t, Op::duplicated) == 3);
  CHECK(count(t, Op::repeated_copy) == 0);
}

TEST_CASE("detect_operations: a row of old parts is not reported again", "[analysis]") {
  // Three parts in a row since frame 0; one copy far off in frame 1. The group got only one new
  // duplicate, so there is no repeated copying in frame 1.
  const std::vector<Keyframe> frames = {
      frame({part({0, 0, 0}), part({2, 0, 0}), part({4, 0, 0})}),
      frame({part({0, 0, 0}), part({2, 0, 0}), part({4, 0, 0}), part({0, 7, 0})})};
  const Timeline t =
      run(frames, {{{0, 0}, {1, 0}}, {{0, 1}, {1, 1}}, {{0, 2}, {1, 2}}, {{1, 3}}});
  CHECK(count(t, Op::repeated_copy) == 0);
  CHECK(count(t, Op::duplicated) == 1);
}

namespace {

// Template A and its copy B (born in frame 1) with the given parts in frames 2 and 3.
Timeline copy_then(Component a2, Component b2, bool b_lives_on = true) {
  const Component a = part({0, 0, 0}, {2, 1, 1}, 12);
  const Component b = part({4, 0, 0}, {2, 1, 1}, 12);
  std::vector<Keyframe> frames = {frame({a}), frame({a, b}), frame({a2, b2}),
                                  frame(b_lives_on ? std::vector<Component>{a2, b2}
                                                   : std::vector<Component>{a2})};
  std::vector<Entries> rows = {{{0, 0}, {1, 0}, {2, 0}, {3, 0}}, {{1, 1}, {2, 1}}};
  if (b_lives_on) rows[1].emplace_back(3, 1);
  return run(frames, rows);
}

bool instanced(const Timeline& t) {
  const auto found = find(t, 1, 2, Op::instanced);
  return found.size() == 1 && found[0].template_flow == 1;
}

}  // namespace

TEST_CASE("detect_operations: a copy edited with its template is instanced", "[analysis]") {
  // Both refined by the same 36 triangles in frame 2: shared evidence.
  const Timeline refined =
      copy_then(part({0, 0, 0}, {2, 1, 1}, 48), part({4, 0, 0}, {2, 1, 1}, 48));
  CHECK(instanced(refined));
  CHECK(count(refined, Op::instanced) == 1);
  CHECK(near(find(refined, 1, 2, Op::instanced).at(0).centroid, {4, 0, 0}));
  // Both stretched by the same ratio and moved by the same vector.
  const Timeline stretched =
      copy_then(part({0, 1, 0}, {3, 1, 1}, 12), part({4, 1, 0}, {3, 1, 1}, 12));
  CHECK(instanced(stretched));
}

TEST_CASE("detect_operations: an unedited copy is not instanced", "[analysis]") {
  // Without a shared edit an instance cannot be told from a copy.
  CHECK_FALSE(instanced(copy_then(part({0, 0, 0}, {2, 1, 1}, 12), part({4, 0, 0}, {2, 1, 1}, 12))));
}

TEST_CASE("detect_operations: copies edited differently are not instanced", "[analysis]") {
  // The copy edited alone.
  CHECK_FALSE(
      instanced(copy_then(part({0, 0, 0}, {2, 1, 1}, 12), part({4, 0, 0}, {2, 1, 1}, 48))));
  // The template edited alone.
  CHECK_FALSE(
      instanced(copy_then(part({0, 0, 0}, {2, 1, 1}, 48), part({4, 0, 0}, {2, 1, 1}, 12))));
  // Both refined, by different amounts.
  CHECK_FALSE(
      instanced(copy_then(part({0, 0, 0}, {2, 1, 1}, 48), part({4, 0, 0}, {2, 1, 1}, 50))));
  // Both stretched, by different ratios.
  CHECK_FALSE(
      instanced(copy_then(part({0, 0, 0}, {3, 1, 1}, 12), part({4, 0, 0}, {4, 1, 1}, 12))));
  // Both refined alike, but moved by different vectors.
  CHECK_FALSE(
      instanced(copy_then(part({0, 1, 0}, {2, 1, 1}, 48), part({4, 0, 0}, {2, 1, 1}, 48))));
  // Refined alike, but the copy is deleted while its template lives on.
  CHECK_FALSE(instanced(
      copy_then(part({0, 0, 0}, {2, 1, 1}, 48), part({4, 0, 0}, {2, 1, 1}, 48), false)));
}

TEST_CASE("detect_operations: events are sorted by frame, flow and op", "[analysis]") {
  // Many events over three frames, generated in a different order than they are listed.
  const std::vector<Keyframe> frames = {
      frame({part({0, 0, 0}), part({5, 0, 0}, {1, 1, 1}, 12, 1)}),
      frame({part({0, 2, 0}, {3, 1, 1}, 30), part({5, 0, 0}, {1, 1, 1}, 12, 1),
             part({9, 0, 0})}),
      frame({part({0, 2, 0}, {3, 1, 1}, 20), part({9, 1, 0})})};
  const Timeline t = run(frames, {{{0, 0}, {1, 0}, {2, 0}}, {{0, 1}, {1, 1}}, {{1, 2}, {2, 1}}});
  REQUIRE(t.events.size() >= 6);
  CHECK(std::is_sorted(t.events.begin(), t.events.end(), [](const Event& a, const Event& b) {
    return std::tie(a.frame, a.flow, a.op) < std::tie(b.frame, b.flow, b.op);
  }));
}

TEST_CASE("detect_operations: flows pointing outside the frames are ignored", "[analysis]") {
  // A broken flow list must not make the analysis read out of range.
  const std::vector<Keyframe> frames = {frame({part({0, 0, 0})}), frame({part({1, 0, 0})})};
  Timeline t = flows(frames, {{{0, 0}, {1, 0}}});
  t.flows.push_back({2, 2, "", {{7, 0}, {1, 9}, {1, 0}}});  // (1, 0) is already flow 1's
  detect_operations(frames, t);
  REQUIRE(t.events.size() == 1);
  CHECK(t.events[0].op == Op::translated);
  CHECK(t.events[0].flow == 1);
}

TEST_CASE("detect_operations: an instance of a farther twin names that twin", "[analysis]") {
  // Twins A (x = 0) and B (x = 10); the copy C appears beside B, so B is its duplication
  // template, but C is later refined together with A alone: A is where the instance came from.
  const Component a = part({0, 0, 0}), b = part({10, 0, 0}), c = part({13, 0, 0});
  Component a2 = a, c2 = c;
  a2.polygons = c2.polygons = 48;
  const std::vector<Keyframe> frames = {frame({a, b}), frame({a, b, c}), frame({a2, b, c2})};
  const Timeline t = run(frames, {{{0, 0}, {1, 0}, {2, 0}}, {{0, 1}, {1, 1}, {2, 1}},
                                  {{1, 2}, {2, 2}}});
  CHECK(find(t, 1, 3, Op::duplicated).at(0).template_flow == 2);
  const auto inst = find(t, 1, 3, Op::instanced);
  REQUIRE(inst.size() == 1);
  CHECK(inst[0].template_flow == 1);
}

TEST_CASE("detect_operations: an instance of a twin beyond the nearest 63 names that twin",
          "[analysis]") {
  // 100 equal twins in a row at x = 0, 3, 6, ...; the copy C appears beside the last one and is
  // later refined together with the first alone, which is 97 twins farther than the nearest.
  std::vector<Component> before, born, refined;
  std::vector<Entries> rows;
  for (uint32_t k = 0; k < 100; ++k) {
    before.push_back(part({3.0 * k, 0, 0}));
    rows.push_back({{0, k}, {1, k}, {2, k}});
  }
  born = before;
  born.push_back(part({3.0 * 99 + 1.5, 4, 0}));
  refined = born;
  refined[0].polygons = refined[100].polygons = 48;
  rows.push_back({{1, 100}, {2, 100}});
  const Timeline t = run({frame(before, 400), frame(born, 400), frame(refined, 400)}, rows);
  const auto inst = find(t, 1, 101, Op::instanced);
  REQUIRE(inst.size() == 1);
  CHECK(inst[0].template_flow == 1);
}
