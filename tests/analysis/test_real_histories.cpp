// Regression tests of issue 7 on the real histories in ../shared/data/histories: each asserts what
// happened in one commit of a public model history, as its owner would read it (measured on the
// files themselves: part boxes, exact moves), not what the engine happened to print. Each skips
// cleanly when its bundle is absent.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "analysis/analyze.hpp"
#include "analysis/make_keyframe.hpp"
#include "io/load_mesh.hpp"
#include "support/shared_histories.hpp"

using namespace meshlog;

namespace {

// One bundle's model, every version that git log lists for it (deletions left out), oldest first,
// analysed as the log analyses a segment.
struct History {
  std::vector<std::string> commits;  // full ids, oldest first
  std::vector<Keyframe> frames;
  Timeline timeline;

  // The frame of the commit whose id starts with `prefix`; -1 when none.
  int frame_of(const std::string& prefix) const {
    for (size_t i = 0; i < commits.size(); ++i)
      if (commits[i].rfind(prefix, 0) == 0) return static_cast<int>(i);
    return -1;
  }
  std::vector<const Event*> events_at(int frame) const {
    std::vector<const Event*> out;
    for (const Event& e : timeline.events)
      if (static_cast<int>(e.frame) == frame) out.push_back(&e);
    return out;
  }
};

std::optional<History> load_history(const std::string& bundle, const std::string& path) {
  const std::filesystem::path file = test::shared_histories() / (bundle + ".bundle");
  if (!std::filesystem::exists(file)) return std::nullopt;
  std::optional<test::BundleVersions> versions = test::read_bundle(file, path);
  if (!versions) return std::nullopt;
  History h;
  h.commits = std::move(versions->commits);
  for (const std::string& bytes : versions->bytes) {
    const LoadResult loaded = load_mesh(bytes, path);
    if (!loaded.ok()) return std::nullopt;
    h.frames.push_back(make_keyframe(loaded.mesh));
  }
  h.timeline = analyze(h.frames);
  return h;
}

#define LOAD_OR_SKIP(var, bundle, path)                              \
  const std::optional<History> var = load_history(bundle, path);    \
  if (!var) {                                                        \
    WARN("skipped: " bundle " is absent from ../shared");           \
    return;                                                          \
  }

size_t count_op(const std::vector<const Event*>& events, Op op) {
  size_t n = 0;
  for (const Event* e : events) n += e->op == op;
  return n;
}

constexpr const char* kSnappy = "heated_bed_support_parts.stl";

}  // namespace

TEST_CASE("real histories: snappy 7d38579 moves one part by exactly (-30, 40, 0)", "[real]") {
  LOAD_OR_SKIP(h, "snappy-heated-bed", kSnappy);
  const int j = h->frame_of("7d38579");
  REQUIRE(j > 0);
  const auto events = h->events_at(j);
  const Event* move = nullptr;
  for (const Event* e : events)
    if (e->op == Op::translated && (e->translation - Vec3(-30, 40, 0)).norm() < 0.01) move = e;
  REQUIRE(move != nullptr);
  for (const Event* e : events) CHECK_FALSE((e->flow == move->flow && e->op != Op::translated));
}

TEST_CASE("real histories: snappy 06aef99 reshapes teeth and moves nothing", "[real]") {
  LOAD_OR_SKIP(h, "snappy-heated-bed", kSnappy);
  const auto events = h->events_at(h->frame_of("06aef99"));
  REQUIRE_FALSE(events.empty());
  CHECK(count_op(events, Op::translated) == 0);
  CHECK(count_op(events, Op::rotated) == 0);
  for (const Event* e : events) {
    CHECK(e->op == Op::reshaped);
    CHECK_FALSE(e->regions.empty());
  }
}

TEST_CASE("real histories: snappy e7a9d23 makes one part 1 mm wider, in x", "[real]") {
  LOAD_OR_SKIP(h, "snappy-heated-bed", kSnappy);
  const auto events = h->events_at(h->frame_of("e7a9d23"));
  REQUIRE(count_op(events, Op::size_increased) == 1);
  CHECK(count_op(events, Op::size_decreased) == 0);
  CHECK(count_op(events, Op::translated) == 0);
  for (const Event* e : events) {
    if (e->op != Op::size_increased) continue;
    CHECK(e->size[0].x() == Approx(49.2).margin(0.05));
    CHECK(e->size[1].x() == Approx(50.2).margin(0.05));
    CHECK(e->size[1].y() == Approx(e->size[0].y()).margin(0.05));
    CHECK(e->size[1].z() == Approx(e->size[0].z()).margin(0.05));
    CHECK_FALSE(e->regions.empty());
  }
}

TEST_CASE("real histories: snappy 93a8e19 and b06dc41 keep all four twins' flows", "[real]") {
  LOAD_OR_SKIP(h, "snappy-heated-bed", kSnappy);
  for (const char* commit : {"93a8e19", "b06dc41"}) {
    INFO(commit);
    const int j = h->frame_of(commit);
    REQUIRE(j > 0);
    const auto events = h->events_at(j);
    CHECK(count_op(events, Op::added) == 0);
    CHECK(count_op(events, Op::deleted) == 0);
    CHECK(count_op(events, Op::duplicated) == 0);
  }
}

TEST_CASE("real histories: snappy 8b7797b restores the version before a9e5dd0", "[real]") {
  LOAD_OR_SKIP(h, "snappy-heated-bed", kSnappy);
  const int j = h->frame_of("8b7797b");
  const int edit = h->frame_of("a9e5dd0");
  REQUIRE(j > 0);
  REQUIRE(edit > 0);
  REQUIRE(static_cast<size_t>(j) < h->timeline.restores.size());
  CHECK(h->timeline.restores[static_cast<size_t>(j)] == edit - 1);
  // Its step is still computed: the platforms shrink back.
  CHECK(count_op(h->events_at(j), Op::size_decreased) == 4);
}

TEST_CASE("real histories: wine rack 7845dae only rounds coordinates", "[real]") {
  LOAD_OR_SKIP(h, "homedecor-wine-rack", "wine_rack.obj");
  const int j = h->frame_of("7845dae");
  REQUIRE(j > 0);
  for (const Event* e : h->events_at(j)) {
    INFO(op_name(e->op));
    // Rounding may make a triangle degenerate, so the count may change; the surface does not.
    const bool polycount = e->op == Op::polycount_increased || e->op == Op::polycount_decreased;
    CHECK(polycount);
    CHECK(e->same_shape);
  }
}

TEST_CASE("real histories: mendel90 56f4495 grows the extruder block by 9.7 in y", "[real]") {
  LOAD_OR_SKIP(h, "mendel90-wades", "wades_extruder.stl");
  const auto events = h->events_at(h->frame_of("56f4495"));
  const Event* grew = nullptr;
  for (const Event* e : events)
    if (e->op == Op::size_increased && e->size[1].y() - e->size[0].y() > 9.6) grew = e;
  REQUIRE(grew != nullptr);
  CHECK(grew->size[0].y() == Approx(52).margin(0.1));
  CHECK(grew->size[1].y() == Approx(61.73).margin(0.1));
  for (const Event* e : events) CHECK_FALSE((e->flow == grew->flow && e->op == Op::size_decreased));
}

TEST_CASE("real histories: kossel 5f05c54 reshapes nut tunnels inside the same boxes", "[real]") {
  LOAD_OR_SKIP(h, "kossel-plate3x", "plate_3x.stl");
  const auto events = h->events_at(h->frame_of("5f05c54"));
  CHECK(count_op(events, Op::size_increased) == 0);
  CHECK(count_op(events, Op::size_decreased) == 0);
  CHECK(count_op(events, Op::translated) == 0);
  CHECK(count_op(events, Op::reshaped) >= 1);
}

TEST_CASE("real histories: prusa 3e2dde5 moves a hole, not the part", "[real]") {
  LOAD_OR_SKIP(h, "prusa-x-end-idler", "x-end-idler.stl");
  const auto events = h->events_at(h->frame_of("3e2dde5"));
  CHECK(count_op(events, Op::translated) == 0);
  CHECK(count_op(events, Op::rotated) == 0);
  REQUIRE(count_op(events, Op::reshaped) == 1);
  for (const Event* e : events) {
    if (e->op != Op::reshaped) continue;
    // The hole left one place and appeared at another: two regions, surface added and removed.
    REQUIRE(e->regions.size() >= 2);
    CHECK(e->regions[0].area_added > 0);
    CHECK(e->regions[0].area_removed > 0);
  }
}

// The flows present in `frame` (the parts that version has).
static std::vector<uint32_t> flows_at(const History& h, int frame) {
  std::vector<uint32_t> out;
  for (const Flow& f : h.timeline.flows)
    for (const auto& [at, component] : f.components)
      if (static_cast<int>(at) == frame) out.push_back(f.id);
  return out;
}

TEST_CASE("real histories: mendel90 19631e8 removes the washer and the idler piece, reshapes the block",
          "[real]") {
  // Measured on the files: before, the block (96.1 x 56.09 x 26), a 17 x 17 x 6 washer at
  // (36, 28, 3) and a 26.4 x 37 x 12 piece at (96, 32.5, 5.87) reaching x = 109.2; after, one
  // part with the block's box and the model's box ending at x = 107.1. Neither small part is on
  // the new surface (at most 1% of their sampled surface within twice the tolerance): they were
  // taken out, not merged into the block. dd06aec puts them back.
  LOAD_OR_SKIP(h, "mendel90-wades", "wades_extruder.stl");
  const int frame = h->frame_of("19631e8");
  REQUIRE(frame > 0);
  REQUIRE(h->frames[frame].components.size() == 1);
  REQUIRE(h->frames[frame - 1].components.size() == 3);
  const std::vector<uint32_t> now = flows_at(*h, frame);
  REQUIRE(now.size() == 1);
  const auto events = h->events_at(frame);
  for (const Event* e : events) {
    if (e->flow != now[0]) continue;
    CHECK(e->op != Op::translated);
    CHECK(e->op != Op::rotated);
  }
  CHECK(count_op(events, Op::reshaped) == 1);
  // The two small parts have no part in this version: each flow ends (deleted) or skips it.
  std::vector<uint32_t> before = flows_at(*h, frame - 1);
  CHECK(before.size() == 3);
  std::erase(before, now[0]);
  CHECK(before.size() == 2);
}

TEST_CASE("real histories: mendel90 dd06aec puts both pieces back, the idler piece 1 mm along x",
          "[real]") {
  // Measured on the files: dd06aec has the washer again as it was, and a 680-triangle 26.42 x 37
  // x 12 piece at (97, 32.5, 5.87): the idler piece of 51399f4 (the same triangle count and box,
  // at (96, 32.5, 5.87)), 1 mm further along x. Both are their flows back after one version
  // without them, not a new part and a deletion.
  LOAD_OR_SKIP(h, "mendel90-wades", "wades_extruder.stl");
  const int frame = h->frame_of("dd06aec");
  REQUIRE(frame > 1);
  REQUIRE(h->frames[frame].components.size() == 3);
  const auto events = h->events_at(frame);
  CHECK(count_op(events, Op::added) == 0);
  CHECK(count_op(h->events_at(frame - 1), Op::deleted) == 0);
  CHECK(flows_at(*h, frame) == flows_at(*h, frame - 2));
  REQUIRE(count_op(events, Op::translated) == 1);
  for (const Event* e : events)
    if (e->op == Op::translated) CHECK((e->translation - Vec3(1, 0, 0)).norm() < 1e-3);
}

TEST_CASE("real histories: prusa aa7f08d fills the eleven shells inside the body", "[real]") {
  // Measured on the files: before, the body and eleven small closed shells at z 1.2 to 7.2
  // inside its box (the trapezoid nut's pieces, 8 to 92 triangles each); after, the body alone,
  // its box unchanged (36.125 x 40.1 x 58), none of the shells' surface on it.
  LOAD_OR_SKIP(h, "prusa-x-end-idler", "x-end-idler.stl");
  const int frame = h->frame_of("aa7f08d");
  REQUIRE(frame > 0);
  REQUIRE(h->frames[frame - 1].components.size() == 12);
  REQUIRE(h->frames[frame].components.size() == 1);
  const auto events = h->events_at(frame);
  CHECK(count_op(events, Op::deleted) == 11);
  CHECK(count_op(events, Op::translated) == 0);
  CHECK(count_op(events, Op::rotated) == 0);
  CHECK(count_op(events, Op::reshaped) == 1);
}

TEST_CASE("real histories: wine rack 211f742 redraws the bottles 0.016 to 0.022 higher", "[real]") {
  // Measured on the files: each of the 24 bottles' box went from z -0.2374..0.2461 to
  // -0.2218..0.2677 (its bottom up 0.016, its top up 0.022), 0.004 towards -y, and from
  // 0.151 to 0.141 across: the redrawn bottles really were moved up, and made slimmer.
  LOAD_OR_SKIP(h, "homedecor-wine-rack", "wine_rack.obj");
  const auto events = h->events_at(h->frame_of("211f742"));
  // The bottles: the parts 0.4835 high before.
  std::vector<uint32_t> bottles;
  for (const Event* e : events)
    if (e->op == Op::size_decreased && std::abs(e->size[0].z() - 0.4835) < 1e-3)
      bottles.push_back(e->flow);
  CHECK(bottles.size() == 24);
  size_t up = 0;
  for (const Event* e : events) {
    if (e->op != Op::translated || std::find(bottles.begin(), bottles.end(), e->flow) == bottles.end())
      continue;
    CHECK(e->translation.z() > 0.0156 - 1e-3);
    CHECK(e->translation.z() < 0.0216 + 1e-3);
    CHECK(std::abs(e->translation.x()) < 2e-3);
    up += 1;
  }
  CHECK(up == 24);
  CHECK(count_op(events, Op::rotated) == 0);
}
