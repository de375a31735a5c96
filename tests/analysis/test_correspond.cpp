#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "analysis/build_flows.hpp"
#include "analysis/correspond.hpp"
#include "analysis/frames_aligned.hpp"
#include "analysis/make_keyframe.hpp"
#include "draw_vec3.hpp"
#include "support/mesh_builders.hpp"

using namespace meshlog;

namespace {

// Keyframes are built by hand from axis-aligned boxes, so every descriptor is known exactly and
// these tests do not depend on make_keyframe.
struct Part {
  Vec3 center;
  Vec3 size;
  uint32_t group = 0;
  int32_t parent = -1;
  uint32_t polygons = 12;
};

Keyframe frame(const std::vector<Part>& parts) {
  Keyframe k;
  if (parts.empty()) return k;
  k.bbox_min = Vec3::Constant(std::numeric_limits<double>::infinity());
  k.bbox_max = -k.bbox_min;
  for (const Part& p : parts) {
    Component c;
    c.polygons = p.polygons;
    c.centroid = p.center;
    c.box_center = p.center;
    Vec3 e = p.size;
    std::sort(e.data(), e.data() + 3, std::greater<>());
    c.extents = e;
    c.volume = e.prod();
    c.area = 2 * (e.x() * e.y() + e.y() * e.z() + e.z() * e.x());
    c.parent = p.parent;
    c.group = p.group;
    k.components.push_back(c);
    k.polygons += p.polygons;
    k.groups = std::max(k.groups, p.group + 1);
    k.bbox_min = k.bbox_min.cwiseMin(p.center - p.size / 2);
    k.bbox_max = k.bbox_max.cwiseMax(p.center + p.size / 2);
  }
  k.scale = (k.bbox_max - k.bbox_min).norm();
  return k;
}

// Expect pred[j][c] == (j-1, p).
void check_link(const Correspondence& r, uint32_t j, uint32_t c, int32_t frame, int32_t p) {
  INFO("frame " << j << " component " << c);
  REQUIRE(j < r.pred.size());
  REQUIRE(c < r.pred[j].size());
  CHECK(r.pred[j][c].frame == frame);
  CHECK(r.pred[j][c].component == p);
}

// Five unlike parts: a base plate with four different objects on it (no twins, all distinct
// shapes), roughly 2 units across.
std::vector<Part> desk() {
  return {
      {{0, 0, 0}, {2, 0.1, 1}, 0},               // 0 plate
      {{-0.6, 0.3, 0}, {0.3, 0.5, 0.2}, 1},      // 1 box
      {{0.1, 0.2, 0.1}, {0.1, 0.3, 0.1}, 2},     // 2 post
      {{0.7, 0.15, -0.2}, {0.4, 0.2, 0.35}, 3},  // 3 block
      {{0.5, 0.1, 0.3}, {0.05, 0.05, 0.6}, 4},   // 4 rod
  };
}

// A table: top (group 0) and four identical legs (group 1) at the corners: the mirror-symmetric
// twins eq. 3 cannot tell apart. Legs 0..3 are components 1..4 at (±0.9, 0.5, ±0.9); leg 3
// (component 4) is the one at +x, +z.
std::vector<Part> table() {
  return {
      {{0, 1, 0}, {2, 0.1, 2}, 0},
      {{-0.9, 0.5, -0.9}, {0.1, 0.9, 0.1}, 1},
      {{-0.9, 0.5, 0.9}, {0.1, 0.9, 0.1}, 1},
      {{0.9, 0.5, -0.9}, {0.1, 0.9, 0.1}, 1},
      {{0.9, 0.5, 0.9}, {0.1, 0.9, 0.1}, 1},
  };
}

// Moves every centre by a deterministic amount of about `amount` per axis: above epsilon, so
// parts are no longer bit-identical and the search path (not the unchanged fast path) decides.
std::vector<Part> jitter(std::vector<Part> parts, double amount) {
  for (size_t i = 0; i < parts.size(); ++i) {
    parts[i].center += amount * Vec3(std::sin(1.0 + i), std::cos(2.0 + i), std::sin(3.0 + 2 * i));
  }
  return parts;
}

}  // namespace

TEST_CASE("correspond: identical frames continue every component", "[analysis]") {
  const std::vector<Keyframe> frames(3, frame(table()));
  const Correspondence r = correspond(frames);
  REQUIRE(r.pred.size() == 3);
  for (uint32_t c = 0; c < 5; ++c) {
    CHECK_FALSE(r.pred[0][c].ok());
    check_link(r, 1, c, 0, c);
    check_link(r, 2, c, 1, c);
  }
}

TEST_CASE("correspond: a deleted part has no successor and the others continue", "[analysis]") {
  std::vector<Part> after = desk();
  after.erase(after.begin() + 2);  // the post goes; file order shifts
  const Correspondence r = correspond({frame(desk()), frame(after)});
  REQUIRE(r.pred[1].size() == 4);
  check_link(r, 1, 0, 0, 0);
  check_link(r, 1, 1, 0, 1);
  check_link(r, 1, 2, 0, 3);
  check_link(r, 1, 3, 0, 4);
}

TEST_CASE("correspond: an added part has no predecessor", "[analysis]") {
  std::vector<Part> after = desk();
  after.insert(after.begin() + 1, Part{{-0.2, 0.4, -0.3}, {0.2, 0.2, 0.2}, 5});
  const Correspondence r = correspond({frame(desk()), frame(after)});
  REQUIRE(r.pred[1].size() == 6);
  CHECK_FALSE(r.pred[1][1].ok());
  check_link(r, 1, 0, 0, 0);
  for (uint32_t c = 2; c < 6; ++c) check_link(r, 1, c, 0, static_cast<int32_t>(c - 1));
}

TEST_CASE("correspond: an edited part keeps its flow", "[analysis]") {
  const Keyframe before = frame(desk());
  std::vector<Part> after = desk();
  SECTION("moved by 10% of the model size") {
    after[3].center += Vec3(0.1 * before.scale, 0, 0);
  }
  SECTION("moved by 20% of the model size") {
    after[1].center += Vec3(0, 0, 0.2 * before.scale);
  }
  SECTION("resized 1.5x") {
    after[3].size *= 1.5;
  }
  SECTION("resized 2x in one direction") {
    after[4].size.z() *= 2;
  }
  SECTION("refined: four times the polygons, same box") {
    after[1].polygons *= 4;
  }
  SECTION("every part nudged and one resized") {
    after = jitter(after, 1e-3);
    after[2].size *= 1.5;
  }
  const Correspondence r = correspond({before, frame(after)});
  for (uint32_t c = 0; c < 5; ++c) check_link(r, 1, c, 0, static_cast<int32_t>(c));
}

TEST_CASE("correspond: an unrelated part far away is not taken for a deleted one", "[analysis]") {
  std::vector<Part> after = desk();
  // The post is deleted and a ball-like cube appears 60% of the model size away.
  const Keyframe before = frame(desk());
  after[2] = Part{{0.1, 0.2 + 0.6 * before.scale, 0.1}, {0.15, 0.15, 0.15}, 2};
  const Correspondence r = correspond({before, frame(after)});
  CHECK_FALSE(r.pred[1][2].ok());
  for (uint32_t c : {0u, 1u, 3u, 4u}) check_link(r, 1, c, 0, static_cast<int32_t>(c));
}

TEST_CASE("correspond: deleting one of four twin legs ends that leg's flow", "[analysis]") {
  double nudge = 0;
  SECTION("unchanged parts") {
    nudge = 0;
  }
  SECTION("every part nudged off its exact position") {
    nudge = 2e-3;
  }
  std::vector<Part> before = table();
  // Frame 1 lists leg 2, the top, leg 0, leg 1: leg 3 (+x, +z) is gone.
  std::vector<Part> after = jitter({before[3], before[0], before[1], before[2]}, nudge);
  REQUIRE(frames_aligned(frame(after), frame(before)));
  const Correspondence r = correspond({frame(before), frame(after)});
  check_link(r, 1, 0, 0, 3);
  check_link(r, 1, 1, 0, 0);
  check_link(r, 1, 2, 0, 1);
  check_link(r, 1, 3, 0, 2);
  const Timeline t = build_flows({frame(before), frame(after)}, r);
  // Exactly one flow ends at frame 0, and it is leg 3's.
  uint32_t ended = 0;
  for (const Flow& f : t.flows) {
    if (f.components.size() == 1) {
      ++ended;
      CHECK(f.components[0] == std::pair<uint32_t, uint32_t>{0, 4});
    }
  }
  CHECK(ended == 1);
}

TEST_CASE("correspond: the moved twin leg is the one whose flow moves", "[analysis]") {
  double nudge = 0;
  SECTION("other parts unchanged") {
    nudge = 0;
  }
  SECTION("every part nudged") {
    nudge = 2e-3;
  }
  std::vector<Part> after = jitter(table(), nudge);
  after[2].center += Vec3(0.6, 0, 0);  // leg at (-x, +z) slides towards the +x legs
  const Correspondence r = correspond({frame(table()), frame(after)});
  for (uint32_t c = 0; c < 5; ++c) check_link(r, 1, c, 0, static_cast<int32_t>(c));
}

TEST_CASE("correspond: a model rotated 90 degrees falls back to eq. 3", "[analysis]") {
  // Unlike parts in a two-level hierarchy; the second frame is the first rotated 90° about z
  // around the origin (x, y -> -y, x) and listed in another order. Distances to the parent (and
  // the origin for roots) survive the rotation, absolute positions do not.
  const std::vector<Part> before = {
      {{1, 0, 0}, {2, 1, 1}, 0},                  // 0 root body
      {{1.5, 0.2, 0}, {0.3, 0.2, 0.1}, 1, 0},     // 1 child of 0
      {{0.4, -0.3, 0.2}, {0.5, 0.1, 0.1}, 2, 0},  // 2 child of 0
      {{3, 1, 0}, {0.2, 0.2, 0.2}, 3},            // 3 separate root
      {{3, 1.3, 0}, {0.05, 0.05, 0.1}, 4, 3},     // 4 child of 3 (not contained, but linked)
  };
  auto rotate = [](Part p) {
    p.center = Vec3(-p.center.y(), p.center.x(), p.center.z());
    p.size = Vec3(p.size.y(), p.size.x(), p.size.z());
    return p;
  };
  // New order: 3, 0, 4, 2, 1; parent indices follow the new order.
  std::vector<Part> after = {rotate(before[3]), rotate(before[0]), rotate(before[4]),
                             rotate(before[2]), rotate(before[1])};
  after[1].parent = -1;
  after[2].parent = 0;
  after[3].parent = 1;
  after[4].parent = 1;
  const Keyframe a = frame(before);
  const Keyframe b = frame(after);
  CHECK_FALSE(frames_aligned(b, a));
  const Correspondence r = correspond({a, b});
  check_link(r, 1, 0, 0, 3);
  check_link(r, 1, 1, 0, 0);
  check_link(r, 1, 2, 0, 4);
  check_link(r, 1, 3, 0, 2);
  check_link(r, 1, 4, 0, 1);
}

TEST_CASE("frames_aligned: in place, moved in part, rotated, empty", "[analysis]") {
  const Keyframe a = frame(desk());
  CHECK(frames_aligned(a, a));
  std::vector<Part> edited = desk();
  edited[1].center.x() += 0.3;  // one of five unique parts moved: still the same coordinates
  edited[2].size *= 1.5;
  CHECK(frames_aligned(frame(edited), a));
  std::vector<Part> shifted = desk();
  for (Part& p : shifted) p.center += Vec3(0.5, 0, 0);  // a new origin for the whole model
  CHECK_FALSE(frames_aligned(frame(shifted), a));
  CHECK(frames_aligned(Keyframe{}, a));
  // Only twins: the legs vote through the "any counterpart" rule.
  std::vector<Part> legs = table();
  legs.erase(legs.begin());
  CHECK(frames_aligned(frame(legs), frame(legs)));
}

TEST_CASE("correspond: a part hidden for two frames rejoins its flow unchanged", "[analysis]") {
  const std::vector<Part> all = desk();
  const std::vector<Part> hidden = {all[0], all[1], all[3], all[4]};
  SECTION("back unchanged: one flow with a gap") {
    const std::vector<Keyframe> frames = {frame(all), frame(all), frame(hidden), frame(hidden),
                                          frame(all)};
    const Correspondence r = correspond(frames);
    check_link(r, 4, 2, 1, 2);
    check_link(r, 1, 2, 0, 2);
    const Timeline t = build_flows(frames, r);
    CHECK(t.flows.size() == 5);
    const Flow& post = t.flows[t.flow_of[0][2] - 1];
    REQUIRE(post.components.size() == 3);
    CHECK(post.components[0] == std::pair<uint32_t, uint32_t>{0, 2});
    CHECK(post.components[1] == std::pair<uint32_t, uint32_t>{1, 2});
    CHECK(post.components[2] == std::pair<uint32_t, uint32_t>{4, 2});
  }
  SECTION("back a little moved (less than a quarter of its box diagonal): the same flow") {
    std::vector<Part> moved = all;
    moved[2].center.x() += 0.2 * moved[2].size.norm();
    const std::vector<Keyframe> frames = {frame(all), frame(all), frame(hidden), frame(hidden),
                                          frame(moved)};
    const Correspondence r = correspond(frames);
    check_link(r, 4, 2, 1, 2);
  }
  SECTION("back far from where it was: a new flow") {
    std::vector<Part> moved = all;
    moved[2].center.x() += 0.3 * moved[2].size.norm();
    const std::vector<Keyframe> frames = {frame(all), frame(all), frame(hidden), frame(hidden),
                                          frame(moved)};
    CHECK_FALSE(correspond(frames).pred[4][2].ok());
  }
  SECTION("back changed: a new flow") {
    std::vector<Part> changed = all;
    changed[2].size *= 1.5;
    const std::vector<Keyframe> frames = {frame(all), frame(all), frame(hidden), frame(hidden),
                                          frame(changed)};
    const Correspondence r = correspond(frames);
    CHECK_FALSE(r.pred[4][2].ok());
    const Timeline t = build_flows(frames, r);
    CHECK(t.flows.size() == 6);
  }
}

TEST_CASE("correspond: the group majority vote overrides a closer part of another group",
          "[analysis]") {
  // Three identical cubes (group 1) in a row; in frame 1 the third slid 0.5 to the right and a
  // slightly wider block (group 2) sits exactly where it was. Greedy alone pairs the block with
  // the third cube: S = alpha * 0.02 / scale, against 0.5 (1 - alpha) / scale for the slid cube.
  // The cubes' group then votes 2:1 for group 1, so the third cube is re-matched to the slid
  // cube, the only free member of group 1, and the block is a new part.
  const Part plate{{1, -0.5, 0}, {3, 0.1, 1}, 0};
  const Vec3 cube(0.1, 0.1, 0.1);
  const std::vector<Part> before = {
      plate, {{0, 0, 0}, cube, 1}, {{1, 0, 0}, cube, 1}, {{2, 0, 0}, cube, 1}};
  const std::vector<Part> after = {plate,
                                   {{0, 0, 0}, cube, 1},
                                   {{1, 0, 0}, cube, 1},
                                   {{2, 0, 0}, {0.12, 0.1, 0.1}, 2},
                                   {{2.5, 0, 0}, cube, 1}};
  const Correspondence r = correspond({frame(before), frame(after)});
  check_link(r, 1, 0, 0, 0);
  check_link(r, 1, 1, 0, 1);
  check_link(r, 1, 2, 0, 2);
  CHECK_FALSE(r.pred[1][3].ok());
  check_link(r, 1, 4, 0, 3);
}

TEST_CASE("correspond: 2,000 random parts in shuffled order are all matched", "[analysis]") {
  // Random boxes in a unit cube, sizes 0.005..0.02, each its own group; frame 1 is a random
  // permutation of frame 0, optionally nudged by 1e-4 so the search path does the work.
  std::mt19937 rng(2024);
  auto unit = [&] { return rng() / 4294967296.0; };
  std::vector<Part> parts;
  for (uint32_t i = 0; i < 2000; ++i) {
    parts.push_back({{unit(), unit(), unit()},
                     {0.005 + 0.015 * unit(), 0.005 + 0.015 * unit(), 0.005 + 0.015 * unit()},
                     i});
  }
  std::vector<uint32_t> order(parts.size());
  std::iota(order.begin(), order.end(), 0u);
  for (size_t i = order.size() - 1; i > 0; --i) std::swap(order[i], order[rng() % (i + 1)]);
  double nudge = 0;
  SECTION("unchanged") {
    nudge = 0;
  }
  SECTION("nudged") {
    nudge = 1e-4;
  }
  std::vector<Part> shuffled;
  for (uint32_t k = 0; k < order.size(); ++k) {
    Part p = parts[order[k]];
    p.center += nudge * draw_vec3([&] { return unit() - 0.5; });
    shuffled.push_back(p);
  }
  const Correspondence r = correspond({frame(parts), frame(shuffled)});
  uint32_t right = 0;
  for (uint32_t k = 0; k < order.size(); ++k) {
    right += r.pred[1][k].frame == 0 && r.pred[1][k].component == static_cast<int32_t>(order[k]);
  }
  CHECK(right == 2000);
}

TEST_CASE("correspond: degenerate sequences do not crash", "[analysis]") {
  CHECK(correspond({}).pred.empty());

  const Correspondence one = correspond({frame(desk())});
  REQUIRE(one.pred.size() == 1);
  for (const Link& l : one.pred[0]) CHECK_FALSE(l.ok());

  // A frame with zero components in the middle: its neighbours cannot skip it in one step, but
  // the unchanged parts rejoin across it through frame skipping.
  const Correspondence gap = correspond({frame(desk()), Keyframe{}, frame(desk())});
  REQUIRE(gap.pred.size() == 3);
  CHECK(gap.pred[1].empty());
  for (uint32_t c = 0; c < 5; ++c) check_link(gap, 2, c, 0, static_cast<int32_t>(c));

  // Scale 0: every part a point at the same place.
  std::vector<Part> points(3, Part{{1, 1, 1}, {0, 0, 0}, 0});
  const Correspondence flat = correspond({frame(points), frame(points)});
  REQUIRE(flat.pred[1].size() == 3);
  for (const Link& l : flat.pred[1]) CHECK(l.ok());

  // Frames of very different scale (a model in metres, then in millimetres): no crash, and
  // each component is the predecessor of at most one.
  std::vector<Part> big = desk();
  for (Part& p : big) {
    p.center *= 1000;
    p.size *= 1000;
  }
  const Correspondence scaled = correspond({frame(desk()), frame(big), frame(desk())});
  std::vector<int> used(5, 0);
  for (const Link& l : scaled.pred[1]) {
    if (l.ok()) ++used[static_cast<size_t>(l.component)];
  }
  for (int u : used) CHECK(u <= 1);

  // Untrusted values: NaN descriptors, out-of-range parents, a huge group index.
  Keyframe odd = frame(desk());
  odd.components[1].centroid.x() = std::numeric_limits<double>::quiet_NaN();
  odd.components[2].parent = 99;
  odd.components[3].parent = 3;
  odd.components[4].group = 0xffffffffu;
  odd.scale = std::numeric_limits<double>::quiet_NaN();
  const Correspondence broken = correspond({odd, odd, frame(desk())});
  REQUIRE(broken.pred.size() == 3);
  CHECK(broken.pred[1][0].ok());
}

TEST_CASE("correspond: through make_keyframe, a moved and a deleted twin leg", "[analysis]") {
  // End to end from meshes: a table top and four identical legs (legs at x = ±0.9, y = ±0.4).
  // Frame 1 moves the leg at (+0.9, -0.4) outward by 0.3; frame 2 deletes the leg at
  // (-0.9, +0.4). Legs are located by their centroids, since make_keyframe orders components by
  // first triangle, which follows the order they were appended.
  auto table_mesh = [](const std::vector<Vec3>& legs) {
    Mesh m = test::box({0, 0, 1}, {2, 1, 0.1});
    for (const Vec3& leg : legs) test::append(m, test::box(leg, {0.1, 0.1, 1}));
    return m;
  };
  const std::vector<Vec3> legs = {{-0.9, -0.4, 0.5}, {-0.9, 0.4, 0.5}, {0.9, -0.4, 0.5},
                                  {0.9, 0.4, 0.5}};
  std::vector<Vec3> moved = legs;
  moved[2].x() += 0.3;
  std::vector<Vec3> deleted = {moved[0], moved[2], moved[3]};
  const std::vector<Keyframe> frames = {make_keyframe(table_mesh(legs)),
                                        make_keyframe(table_mesh(moved)),
                                        make_keyframe(table_mesh(deleted))};
  REQUIRE(frames[0].components.size() == 5);
  REQUIRE(frames[1].components.size() == 5);
  REQUIRE(frames[2].components.size() == 4);
  auto find = [](const Keyframe& k, const Vec3& at) {
    for (uint32_t c = 0; c < k.components.size(); ++c) {
      if ((k.components[c].centroid - at).norm() < 1e-9) return static_cast<int32_t>(c);
    }
    return int32_t{-1};
  };
  const Correspondence r = correspond(frames);
  for (size_t l = 0; l < 4; ++l) {
    INFO("leg " << l);
    const int32_t before = find(frames[0], legs[l]);
    const int32_t after = find(frames[1], moved[l]);
    REQUIRE(before >= 0);
    REQUIRE(after >= 0);
    CHECK(r.pred[1][static_cast<uint32_t>(after)].component == before);
  }
  const Timeline t = build_flows(frames, r);
  const uint32_t gone = t.flow_of[1][static_cast<uint32_t>(find(frames[1], moved[1]))];
  // The deleted leg's flow ends at frame 1; every other flow reaches frame 2.
  for (const Flow& f : t.flows) {
    CHECK((f.components.back().first == 1) == (f.id == gone));
  }
}

TEST_CASE("correspond: twins hidden one after the other each rejoin their own flow", "[analysis]") {
  // Two identical columns A and B (one group) on a floor. A is hidden in frames 2-3 and back in
  // 4, exactly where it was; B is hidden in frame 4 and back in 5. Matching 4 -> 3 alone would
  // take B's end in frame 3 for the returning A (a twin, within reach): the flows must instead
  // say that nothing moved.
  const Part floor{{0, 0, 0}, {20, 10, 0.2}, 0};
  const Part a{{-6, 0, 2}, {0.5, 0.4, 3.5}, 1};
  const Part b{{-3, 0, 5}, {0.5, 0.4, 3.5}, 1};
  const Part other{{6, 2, 1}, {1, 2, 3}, 2};
  std::vector<Keyframe> frames = {
      frame({floor, a, b, other}), frame({floor, a, b, other}), frame({floor, b, other}),
      frame({floor, b, other}),    frame({floor, a, other}),    frame({floor, a, b, other})};
  const Correspondence r = correspond(frames);
  // Frame 4's A (component 1) continues frame 1's A; frame 5's B (component 2) continues frame
  // 3's B (component 1), across the frame without it.
  check_link(r, 4, 1, 1, 1);
  check_link(r, 5, 2, 3, 1);
  check_link(r, 5, 1, 4, 1);
}

TEST_CASE("correspond: a twin back where it was hidden leaves its neighbour's edit alone",
          "[analysis]") {
  // Identical columns A and B on a floor. A is hidden in frame 2 and back in frame 3, exactly
  // where it was; in the same step B is shrunk about its centre. Matching 3 -> 2 alone gives old
  // B to the returning A (a translated twin within reach, while the shrunk B is another shape),
  // and frame skipping then takes A back to its own flow: old B must continue into the shrunk
  // B, not read as deleted beside an added part.
  auto columns = [](bool with_a, double b_scale) {
    Mesh m = test::box({0, 0, 0}, {20, 10, 0.2});
    if (with_a) test::append(m, test::box({-6, 0, 2}, {0.5, 0.4, 3.5}));
    test::append(m, test::box({-3, 0, 2}, b_scale * Vec3(0.5, 0.4, 3.5)));
    test::append(m, test::box({6, 2, 1}, {1, 2, 3}));
    return m;
  };
  const std::vector<Keyframe> frames = {
      make_keyframe(columns(true, 1)), make_keyframe(columns(true, 1)),
      make_keyframe(columns(false, 1)), make_keyframe(columns(true, 0.6))};
  REQUIRE(frames[3].components.size() == 4);
  const Correspondence r = correspond(frames);
  check_link(r, 3, 1, 1, 1);  // A, from frame 1 across the frame without it
  check_link(r, 3, 2, 2, 1);  // the shrunk B, from B
}

TEST_CASE("correspond: a deleted leg and a pasted copy of another are not one leg moved",
          "[analysis]") {
  // A large leg at (-0.9, -0.4) and a small one of the same proportions at (0.9, 0.4). The large
  // one is deleted and a copy of the small one pasted 0.2 beside where it stood: by S that is the
  // large leg moved and shrunk to two thirds, but it is a copy of a part still there.
  auto table_mesh = [](bool edited) {
    Mesh m = test::box({0, 0, 1.6}, {2, 1, 0.1});
    test::append(m, test::box({0.9, 0.4, 0.5}, {0.1, 0.1, 1}));
    if (edited)
      test::append(m, test::box({-0.7, -0.4, 0.5}, {0.1, 0.1, 1}));
    else
      test::append(m, test::box({-0.9, -0.4, 0.75}, {0.15, 0.15, 1.5}));
    return m;
  };
  const std::vector<Keyframe> frames = {make_keyframe(table_mesh(false)),
                                        make_keyframe(table_mesh(true))};
  REQUIRE(frames[1].components.size() == 3);
  const Correspondence r = correspond(frames);
  for (uint32_t c = 0; c < 3; ++c) {
    const Component& part = frames[1].components[c];
    INFO("part at " << part.centroid.transpose());
    CHECK(r.pred[1][c].ok() == (part.centroid.x() > -0.5));
  }
}

TEST_CASE("correspond: a part scaled alike on every axis and moved away continues its flow",
          "[analysis]") {
  // The desk's block doubled in size and moved by 1.2 (twice its old size is 1.1, its new one
  // 2.2): further than S accepts for such a change, but nothing else has its proportions.
  const std::vector<Part> all = desk();
  std::vector<Part> scaled = all;
  scaled[3].size *= 2;
  scaled[3].center += Vec3(0, 1.2, 0);
  std::vector<Part> far = all;  // the same, moved by more than twice its new size
  far[3].size *= 2;
  far[3].center += Vec3(0, 5, 0);
  SECTION("near") {
    check_link(correspond({frame(all), frame(scaled)}), 1, 3, 0, 3);
  }
  SECTION("far") {
    CHECK_FALSE(correspond({frame(all), frame(far)}).pred[1][3].ok());
  }
}
