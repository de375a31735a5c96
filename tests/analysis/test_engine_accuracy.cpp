// End-to-end accuracy of the engine (make_keyframe + analyze) on generated edit sequences whose
// truth is known by construction (fixtures/generate_sequence), and a smoke run on real histories.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <map>
#include <numbers>
#include <optional>
#include <tuple>
#include <string>
#include <vector>

#include "analysis/analyze.hpp"
#include "analysis/make_keyframe.hpp"
#include "generate_sequence.hpp"
#include "io/load_mesh.hpp"
#include "split_parts.hpp"
#include "support/shared_histories.hpp"

using namespace meshlog;

namespace {

struct Score {
  int truth = 0, reported = 0, matched = 0;
};

double ratio(int a, int b) { return b == 0 ? 1.0 : static_cast<double>(a) / b; }

struct Tally {
  int sequences = 0;
  std::array<Score, kOpCount> per_op{};
  std::vector<std::string> misses, false_reports;
};

const FramePart* frame_part(const GeneratedSequence& s, uint32_t frame, uint32_t part) {
  for (const auto& fp : s.parts[frame]) {
    if (fp.part == part) return &fp;
  }
  return nullptr;
}

// The generator part a flow is at `frame`, or nothing when the flow has no component there.
const FramePart* part_of_flow(const GeneratedSequence& s, const Timeline& t, int64_t flow,
                              uint32_t frame) {
  if (flow < 1 || flow > static_cast<int64_t>(t.flows.size()) || frame >= s.parts.size()) {
    return nullptr;
  }
  for (auto [f, c] : t.flows[static_cast<size_t>(flow - 1)].components) {
    if (f == frame) return c < s.parts[frame].size() ? &s.parts[frame][c] : nullptr;
  }
  return nullptr;
}

std::string vec(const Vec3& v) { return fmt::format("({:.4g}, {:.4g}, {:.4g})", v.x(), v.y(), v.z()); }

// What an event must carry, beyond its (frame, op, part), to match the truth.
struct Rules {
  double translation = 1e-4;  // translated: within this much of the model size
  // The fields of issue 7: rotated within 1° and its axis within 2° (of the turn or of one that
  // gives the same surface); size_* with the box after within 1e-3 of the model size; reshaped
  // with a region centroid within 5% of the model size of the dent; polycount_* with the true
  // same_shape; model_transformed with its rotation within 1°, scale within 1e-3 and
  // translation within 1e-3 of the model size.
  bool fields = false;
};

double degrees_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() * 180 / std::numbers::pi;
}

std::string rotation_problem(const Event& e, const TruthEvent& truth) {
  std::vector<AxisAngle> want = truth.equivalent_rotations;
  want.insert(want.begin(), truth.rotation);
  for (const auto& w : want) {
    double axis = std::acos(std::clamp(std::abs(e.rotation_axis.normalized().dot(w.axis)), 0.0, 1.0));
    bool flipped = e.rotation_axis.dot(w.axis) < 0;
    if (flipped && w.degrees < 179) continue;  // only a half turn is the same about -axis
    if (std::abs(e.rotation_degrees - w.degrees) <= 1 && axis * 180 / std::numbers::pi <= 2) return "";
  }
  return fmt::format("{:.4g}° about {} want {:.4g}° about {}", e.rotation_degrees,
                     vec(e.rotation_axis), truth.rotation.degrees, vec(truth.rotation.axis));
}

// The reason an event that names the truth's (frame, op, part) still does not match it under
// `rules.fields`, or "".
std::string field_problem(const Event& e, const TruthEvent& truth, double scale) {
  switch (e.op) {
    case Op::rotated: return rotation_problem(e, truth);
    case Op::size_increased:
    case Op::size_decreased:
      if ((e.size[1] - truth.size[1]).cwiseAbs().maxCoeff() <= 1e-3 * scale) return "";
      return fmt::format("box after {} want {}", vec(e.size[1]), vec(truth.size[1]));
    case Op::reshaped:
      for (const Region& r : e.regions) {
        if ((r.centroid - truth.region_centre).norm() <= 0.05 * scale) return "";
      }
      return fmt::format("{} regions, none near {}", e.regions.size(), vec(truth.region_centre));
    case Op::polycount_increased:
    case Op::polycount_decreased:
      return e.same_shape == truth.same_shape
                 ? ""
                 : fmt::format("same_shape {} want {}", e.same_shape, truth.same_shape);
    case Op::model_transformed: {
      const Similarity &a = e.transform, &b = truth.transform;
      if (degrees_between(a.rotation, b.rotation) <= 1 && std::abs(a.scale - b.scale) <= 1e-3 &&
          (a.translation - b.translation).norm() <= 1e-3 * scale) {
        return "";
      }
      return fmt::format("rotation off by {:.3g}°, scale {:.6g} want {:.6g}, translation {} want {}",
                         degrees_between(a.rotation, b.rotation), a.scale, b.scale,
                         vec(a.translation), vec(b.translation));
    }
    default: return "";
  }
}

// Matches the engine's events to the truth by (frame, op, part). Copies also need a template of
// the truth template's shape (twins cannot be told apart) and the translation from the template
// the engine chose; moves need the true translation; `rules` adds the fields of issue 7.
// model_transformed belongs to no part and is matched by frame.
void score(const GeneratedSequence& s, const Timeline& timeline, Tally& tally,
           const Rules& rules = {}) {
  const double tolerance = rules.translation * s.scale;
  std::map<std::tuple<uint32_t, Op, uint32_t>, std::vector<const TruthEvent*>> open;
  for (const auto& e : s.truth) {
    open[{e.frame, e.op, e.part}].push_back(&e);
    tally.per_op[static_cast<int>(e.op)].truth++;
  }
  auto name = [&](uint32_t part) { return part == kNoPart ? std::string("the model") : s.part_names[part]; };
  for (const Event& e : timeline.events) {
    tally.per_op[static_cast<int>(e.op)].reported++;
    std::string where = fmt::format("{}: frame {} {} flow {}", s.name, e.frame, op_name(e.op), e.flow);
    if (e.op == Op::model_transformed) {
      auto it = open.find({e.frame, e.op, kNoPart});
      std::string problem = it == open.end() || it->second.empty() ? "not in the truth"
                            : rules.fields ? field_problem(e, *it->second.back(), s.scale)
                                           : "";
      if (!problem.empty()) {
        tally.false_reports.push_back(where + " (" + problem + ")");
        continue;
      }
      it->second.pop_back();
      tally.per_op[static_cast<int>(e.op)].matched++;
      continue;
    }
    uint32_t at = e.op == Op::deleted ? e.frame - 1 : e.frame;
    bool before_first = e.op == Op::deleted && e.frame == 0;
    const FramePart* part = before_first ? nullptr : part_of_flow(s, timeline, e.flow, at);
    if (!part) {
      tally.false_reports.push_back(where + " (the flow has no component there)");
      continue;
    }
    where += " = " + name(part->part);
    auto it = open.find({e.frame, e.op, part->part});
    if (it == open.end() || it->second.empty()) {
      tally.false_reports.push_back(where + " (not in the truth)");
      continue;
    }
    const TruthEvent& truth = *it->second.back();
    std::string problem;
    const FramePart* engine_template = nullptr;
    if (truth.template_part >= 0) {
      const FramePart* want = frame_part(s, e.frame, static_cast<uint32_t>(truth.template_part));
      engine_template = part_of_flow(s, timeline, e.template_flow, e.frame);
      if (!engine_template) {
        problem = fmt::format("no template (want {})", name(static_cast<uint32_t>(truth.template_part)));
      } else if (!want || engine_template->shape != want->shape) {
        problem = fmt::format("template {} is not a twin of {}", name(engine_template->part),
                              name(static_cast<uint32_t>(truth.template_part)));
      }
    }
    if (problem.empty() && e.op == Op::translated) {
      Vec3 expected = engine_template ? Vec3(part->centroid - engine_template->centroid)
                                      : truth.translation;
      if ((e.translation - expected).norm() > tolerance) {
        problem = fmt::format("translation {} want {}", vec(e.translation), vec(expected));
      }
    }
    if (problem.empty() && e.op == Op::repeated_copy) {
      Vec3 offset = part->centroid - engine_template->centroid;
      if ((e.multiple * e.step - offset).norm() > tolerance ||
          std::abs(e.step.norm() - truth.step.norm()) > tolerance) {
        problem = fmt::format("{} x step {} want {} x {}", e.multiple, vec(e.step), truth.multiple,
                              vec(truth.step));
      }
    }
    if (problem.empty() && rules.fields) problem = field_problem(e, truth, s.scale);
    if (!problem.empty()) {
      tally.false_reports.push_back(where + " (" + problem + ")");
      continue;
    }
    it->second.pop_back();
    tally.per_op[static_cast<int>(e.op)].matched++;
  }
  for (const auto& [key, left] : open) {
    for (const TruthEvent* e : left) {
      std::string what = fmt::format("{}: frame {} {} {}", s.name, e->frame, op_name(e->op),
                                     name(e->part));
      if (e->template_part >= 0) what += " from " + name(static_cast<uint32_t>(e->template_part));
      tally.misses.push_back(what);
    }
  }
}

// The shared real models (fence, childHut, sofa) as (name, parts), those that are there.
std::vector<std::pair<std::string, std::vector<NamedPart>>> real_models() {
  std::vector<std::pair<std::string, std::vector<NamedPart>>> all;
  const std::filesystem::path models = MESHLOG_SHARED_DIR "/data/models";
  for (const char* file : {"fence.obj", "childHut.obj", "sofa.obj"}) {
    std::FILE* f = std::fopen((models / file).c_str(), "rb");
    if (!f) continue;
    std::string text;
    char buffer[65536];
    for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
    std::fclose(f);
    all.emplace_back(std::filesystem::path(file).stem().string(), split_parts(read_base_obj(text)));
  }
  return all;
}

std::vector<GenerateOptions> suite() {
  std::vector<GenerateOptions> all;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    GenerateOptions o;
    o.seed = seed;
    o.base = seed <= 10 ? BaseModel::building : BaseModel::furniture;
    o.parts = 200 + static_cast<uint32_t>((seed * 37) % 300);
    o.frames = 6 + static_cast<uint32_t>(seed % 4);
    o.shuffle_order = seed % 7 == 0;  // files need not keep their parts in order
    all.push_back(o);
  }
  // Focused mixes, so rare operations are seen often enough to be measured.
  auto focused = [&](uint64_t seed, BaseModel base, std::vector<Edit> edits) {
    GenerateOptions o;
    o.seed = seed;
    o.base = base;
    o.parts = 300;
    o.frames = 8;
    o.edits = std::move(edits);
    all.push_back(o);
  };
  focused(101, BaseModel::building, {Edit::remove, Edit::add});
  focused(102, BaseModel::furniture, {Edit::remove, Edit::hide});
  focused(103, BaseModel::building, {Edit::repeated_copy, Edit::instance, Edit::duplicate});
  focused(104, BaseModel::furniture, {Edit::instance, Edit::repeated_copy});
  focused(105, BaseModel::building, {Edit::refine, Edit::coarsen, Edit::refine_move});
  focused(106, BaseModel::furniture, {Edit::resize, Edit::move_resize, Edit::move});
  GenerateOptions still;  // identical consecutive frames: nothing to report
  still.seed = 107;
  still.frames = 5;
  still.still_probability = 1;
  all.push_back(still);
  // The real models, each component a part.
  for (const auto& [name, parts] : real_models()) {
    for (uint64_t seed : {201, 202}) {
      GenerateOptions o;
      o.seed = seed;
      o.base = BaseModel::parts;
      o.base_parts = parts;
      o.name = fmt::format("{}-{}", name, seed);
      o.frames = 7;
      o.max_edits = 3;
      all.push_back(o);
    }
  }
  return all;
}

// Runs a shell command; returns its stdout, or nothing when it failed.
// Runs the engine over every sequence of `suite`, scoring it by `rules`.
Tally run_suite(const std::vector<GenerateOptions>& sequences, const Rules& rules = {}) {
  Tally tally;
  for (const auto& options : sequences) {
    GeneratedSequence s = generate_sequence(options);
    std::vector<Keyframe> frames;
    for (const auto& mesh : s.frames) frames.push_back(make_keyframe(mesh));
    score(s, analyze(frames), tally, rules);
    tally.sequences++;
  }
  return tally;
}

Score total(const Tally& tally) {
  Score all;
  for (const Score& k : tally.per_op) {
    all.truth += k.truth;
    all.reported += k.reported;
    all.matched += k.matched;
  }
  return all;
}

// The per-op table, then the first 20 misses and false reports.
std::string report(const Tally& tally) {
  std::string table = fmt::format("{} sequences\n{:<20} {:>6} {:>8} {:>7} {:>9} {:>7}\n",
                                  tally.sequences, "op", "truth", "reported", "matched",
                                  "precision", "recall");
  auto row = [&](std::string_view name, const Score& k) {
    table += fmt::format("{:<20} {:>6} {:>8} {:>7} {:>9.3f} {:>7.3f}\n", name, k.truth,
                         k.reported, k.matched, ratio(k.matched, k.reported),
                         ratio(k.matched, k.truth));
  };
  for (int op = 0; op < kOpCount; ++op) row(op_name(static_cast<Op>(op)), tally.per_op[op]);
  row("all", total(tally));
  std::string details = fmt::format("misses ({}):\n", tally.misses.size());
  for (size_t i = 0; i < tally.misses.size() && i < 20; ++i) details += "  " + tally.misses[i] + "\n";
  details += fmt::format("false reports ({}):\n", tally.false_reports.size());
  for (size_t i = 0; i < tally.false_reports.size() && i < 20; ++i) {
    details += "  " + tally.false_reports[i] + "\n";
  }
  return table + details;
}

// The edits of real histories (issue 7) on the synthetic bases and the real models: every mix
// has them all, some weigh one kind so each op has 30+ truth events.
std::vector<GenerateOptions> issue7_suite() {
  const std::vector<Edit> all_edits = {Edit::turn,    Edit::turn_twins, Edit::move_twin,
                                       Edit::stretch, Edit::dent,       Edit::retessellate,
                                       Edit::round,   Edit::transform_model};
  std::vector<GenerateOptions> all;
  auto add = [&](uint64_t seed, BaseModel base, std::vector<Edit> edits,
                 uint32_t polygons_per_part = 0, std::string name = "",
                 std::vector<NamedPart> parts = {}) {
    GenerateOptions o;
    o.seed = seed;
    o.base = base;
    o.base_parts = std::move(parts);
    o.name = std::move(name);
    o.parts = 150 + static_cast<uint32_t>((seed * 37) % 150);
    o.polygons_per_part = polygons_per_part;
    o.frames = 8;
    o.max_edits = 3;
    o.edits = std::move(edits);
    all.push_back(o);
  };
  for (uint64_t seed = 301; seed <= 312; ++seed) {
    add(seed, seed % 2 ? BaseModel::building : BaseModel::furniture, all_edits);
  }
  // Finely tessellated parts, where a dent can be local.
  for (uint64_t seed = 313; seed <= 316; ++seed) {
    add(seed, seed % 2 ? BaseModel::building : BaseModel::furniture,
        {Edit::dent, Edit::stretch, Edit::retessellate, Edit::round}, 800);
    all.back().frames = 12;
    all.back().min_edits = 3;
    all.back().max_edits = 6;
  }
  add(317, BaseModel::building, {Edit::stretch, Edit::move_twin, Edit::transform_model});
  add(318, BaseModel::furniture, {Edit::stretch, Edit::move_twin, Edit::retessellate});
  add(319, BaseModel::building, {Edit::turn, Edit::move_twin, Edit::round});
  add(320, BaseModel::furniture, {Edit::transform_model, Edit::retessellate, Edit::turn});
  add(323, BaseModel::building, {Edit::transform_model, Edit::stretch, Edit::move_twin});
  add(324, BaseModel::furniture, {Edit::transform_model, Edit::stretch, Edit::move_twin});
  for (const auto& [file, parts] : real_models()) {
    for (uint64_t seed : {321, 322}) {
      add(seed, BaseModel::parts, all_edits, 0, fmt::format("{}-{}", file, seed), parts);
    }
  }
  return all;
}

}  // namespace

TEST_CASE("analyze: finds the injected edits of generated sequences", "[accuracy]") {
  Tally tally = run_suite(suite());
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
  for (const auto& options : issue7_suite()) {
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

TEST_CASE("analyze: finds turned, reshaped, stretched and re-exported parts and model transforms",
          "[accuracy][accuracy7]") {
  Tally tally = run_suite(issue7_suite(), Rules{1e-3, true});
  Score all = total(tally);
  INFO(report(tally));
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
