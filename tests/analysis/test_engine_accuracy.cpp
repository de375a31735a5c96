// End-to-end accuracy of the engine (make_keyframe + analyze) on generated edit sequences whose
// truth is known by construction (fixtures/accuracy_suites), and a smoke run on real histories.
#include <catch2/catch.hpp>
#include <filesystem>
#include <optional>

#include "accuracy_suites.hpp"
#include "analysis/analyze.hpp"
#include "analysis/make_keyframe.hpp"
#include "io/load_mesh.hpp"
#include "support/shared_histories.hpp"

using namespace meshlog;

namespace {

std::filesystem::path models() {
  return MESHLOG_SHARED_DIR "/data/models";
}

}  // namespace

TEST_CASE("analyze: finds the injected edits of generated sequences", "[accuracy]") {
  Tally tally = run_suite(suite(models()));
  Score all = total(tally);
  INFO(report(tally));
  REQUIRE(all.truth > 500);
  CHECK(ratio(all.matched, all.reported) >= 0.98);
  CHECK(ratio(all.matched, all.truth) >= 0.98);
  for (int op = 0; op < kOpCount; ++op) {
    const Score& k = tally.per_op[op];
    INFO("op " << op_name(static_cast<Op>(op)));
    if (static_cast<Op>(op) < Op::rotated) CHECK(k.truth > 0);  // every operation of the paper
    // The ops of issue 7 have no truth here (their suite is below): every report of them is
    // false; a per-op ratio of a handful of events says nothing, so their count is bounded
    // instead, at 1% of the injected operations.
    if (k.truth == 0) {
      CHECK(k.reported <= all.truth / 100);
      continue;
    }
    CHECK(ratio(k.matched, k.reported) >= 0.9);
    CHECK(ratio(k.matched, k.truth) >= 0.9);
  }
}

// The scoring itself: a timeline made from the truth (a turn reported as one of its equivalent
// rotations, a half turn about -axis) matches every event, and a wrong field is caught.
TEST_CASE("score: a timeline told the truth scores 1 on the issue-7 suite", "[accuracy]") {
  for (const auto& options : issue7_suite(models())) {
    GeneratedSequence s = generate_sequence(options);
    INFO(s.name);
    Timeline told;
    for (uint32_t part = 0; part < s.part_names.size(); ++part) {
      Flow flow;
      flow.id = part + 1;
      for (uint32_t f = 0; f < s.parts.size(); ++f) {
        for (uint32_t c = 0; c < s.parts[f].size(); ++c) {
          if (s.parts[f][c].part == part) flow.components.emplace_back(f, c);
        }
      }
      told.flows.push_back(flow);
    }
    for (const TruthEvent& t : s.truth) {
      Event e;
      e.frame = t.frame;
      e.op = t.op;
      e.flow = t.part == kNoPart ? 0 : t.part + 1;
      e.translation = t.translation;
      const AxisAngle& turn =
          t.equivalent_rotations.empty() ? t.rotation : t.equivalent_rotations.back();
      bool half = turn.degrees > 179.999;
      e.rotation_axis = half ? Vec3(-turn.axis) : turn.axis;
      e.rotation_degrees = turn.degrees;
      e.size = t.size;
      if (t.op == Op::reshaped) e.regions.push_back(Region{.centroid = t.region_centre});
      e.same_shape = t.same_shape;
      e.transform = t.transform;
      told.events.push_back(e);
    }
    Tally tally;
    score(s, told, tally, Rules{1e-3, true});
    INFO(report(tally));
    CHECK(tally.misses.empty());
    CHECK(tally.false_reports.empty());
    // One degree and a half off about the same axis is too far.
    for (Event& e : told.events) {
      if (e.op == Op::rotated) e.rotation_degrees = std::max(0.5, e.rotation_degrees - 1.5);
      if (e.op == Op::model_transformed) e.transform.scale += 2e-3;
    }
    Tally off;
    score(s, told, off, Rules{1e-3, true});
    CHECK(off.per_op[static_cast<int>(Op::rotated)].matched == 0);
    CHECK(off.per_op[static_cast<int>(Op::model_transformed)].matched == 0);
  }
}

// On three samples of the suite (its seeds, and moved by 1000 and 2000): the stretched parts of
// other samples were read as moved and turned, where the first one happened to hold few.
TEST_CASE("analyze: finds turned, reshaped, stretched and re-exported parts and model transforms",
          "[accuracy][accuracy7]") {
  for (uint64_t offset : {0, 1000, 2000}) {
    Tally tally = run_suite(issue7_suite(models()), Rules{1e-3, true}, offset);
    Score all = total(tally);
    INFO("seeds moved by " << offset << "\n" << report(tally));
    CHECK(ratio(all.matched, all.reported) >= 0.95);
    CHECK(ratio(all.matched, all.truth) >= 0.95);
    for (Op op : {Op::translated, Op::polycount_increased, Op::size_increased, Op::size_decreased,
                  Op::rotated, Op::reshaped, Op::model_transformed}) {
      const Score& k = tally.per_op[static_cast<int>(op)];
      INFO("op " << op_name(op));
      CHECK(k.truth >= 30);
      CHECK(ratio(k.matched, k.truth) >= 0.9);
    }
    for (int op = 0; op < kOpCount; ++op) {  // the ops above, and those it should not provoke
      const Score& k = tally.per_op[op];
      INFO("op " << op_name(static_cast<Op>(op)));
      if (k.truth == 0) {
        CHECK(k.reported <= all.truth / 100);  // as in the suite above
      } else {
        CHECK(ratio(k.matched, k.reported) >= 0.9);
      }
    }
  }
}

TEST_CASE("analyze: the real histories load and analyse frame by frame", "[accuracy]") {
  const std::filesystem::path histories = test::shared_histories();
  if (!std::filesystem::exists(histories)) {
    WARN("skipped: " << histories << " is absent");
    return;
  }
  int bundles = 0;
  for (const auto& entry : std::filesystem::directory_iterator(histories)) {
    if (entry.path().extension() != ".bundle") continue;
    ++bundles;
    INFO(entry.path().stem().string());
    const std::optional<test::BundleVersions> versions = test::read_bundle(entry.path());
    REQUIRE(versions);
    REQUIRE(versions->commits.size() >= 2);
    std::vector<Keyframe> frames;
    for (size_t i = 0; i < versions->bytes.size(); ++i) {
      LoadResult loaded = load_mesh(versions->bytes[i], versions->path);
      INFO(versions->commits[i] << ": " << loaded.error);
      REQUIRE(loaded.ok());
      frames.push_back(make_keyframe(loaded.mesh));
      CHECK(!frames.back().components.empty());
    }
    Timeline timeline;
    REQUIRE_NOTHROW(timeline = analyze(frames));
    CHECK(timeline.flow_of.size() == frames.size());
  }
  CHECK(bundles > 0);
}
