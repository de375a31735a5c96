// End-to-end accuracy of the engine (make_keyframe + analyze) on generated edit sequences whose
// truth is known by construction (fixtures/generate_sequence), and a smoke run on real histories.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <cctype>
#include <map>
#include <optional>
#include <tuple>
#include <unistd.h>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/analyze.hpp"
#include "analysis/make_keyframe.hpp"
#include "generate_sequence.hpp"
#include "io/load_mesh.hpp"
#include "split_parts.hpp"

using namespace meshlog;

namespace {

struct Score {
  int truth = 0, reported = 0, matched = 0;
};

struct Tally {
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

// Matches the engine's events to the truth by (frame, op, part). Copies also need a template of
// the truth template's shape (twins cannot be told apart) and the translation from the template
// the engine chose; moves need the true translation. Tolerance: 1e-4 of the model size.
void score(const GeneratedSequence& s, const Timeline& timeline, Tally& tally) {
  const double tolerance = 1e-4 * s.scale;
  std::map<std::tuple<uint32_t, Op, uint32_t>, std::vector<const TruthEvent*>> open;
  for (const auto& e : s.truth) {
    open[{e.frame, e.op, e.part}].push_back(&e);
    tally.per_op[static_cast<int>(e.op)].truth++;
  }
  auto name = [&](uint32_t part) { return s.part_names[part]; };
  for (const Event& e : timeline.events) {
    tally.per_op[static_cast<int>(e.op)].reported++;
    std::string where = fmt::format("{}: frame {} {} flow {}", s.name, e.frame, op_name(e.op), e.flow);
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
  const std::filesystem::path models = MESHLOG_SHARED_DIR "/data/models";
  for (const char* file : {"fence.obj", "childHut.obj", "sofa.obj"}) {
    std::FILE* f = std::fopen((models / file).c_str(), "rb");
    if (!f) continue;
    std::string text;
    char buffer[65536];
    for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
    std::fclose(f);
    auto parts = split_parts(read_base_obj(text));
    for (uint64_t seed : {201, 202}) {
      GenerateOptions o;
      o.seed = seed;
      o.base = BaseModel::parts;
      o.base_parts = parts;
      o.name = fmt::format("{}-{}", std::filesystem::path(file).stem().string(), seed);
      o.frames = 7;
      o.max_edits = 3;
      all.push_back(o);
    }
  }
  return all;
}

double ratio(int a, int b) { return b == 0 ? 1.0 : static_cast<double>(a) / b; }

// Runs a shell command; returns its stdout, or nothing when it failed.
std::optional<std::string> run(const std::string& command) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return std::nullopt;
  std::string out;
  char buffer[65536];
  for (size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe.get())) > 0;) out.append(buffer, n);
  if (pclose(pipe.release()) != 0) return std::nullopt;
  return out;
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

TEST_CASE("analyze: finds the injected edits of generated sequences", "[accuracy]") {
  Tally tally;
  int sequences = 0;
  for (const auto& options : suite()) {
    GeneratedSequence s = generate_sequence(options);
    std::vector<Keyframe> frames;
    for (const auto& mesh : s.frames) frames.push_back(make_keyframe(mesh));
    score(s, analyze(frames), tally);
    ++sequences;
  }
  Score all;
  std::string table = fmt::format("{} sequences\n{:<20} {:>6} {:>8} {:>7} {:>9} {:>7}\n",
                                  sequences, "op", "truth", "reported", "matched", "precision",
                                  "recall");
  for (int op = 0; op < kOpCount; ++op) {
    const Score& k = tally.per_op[op];
    all.truth += k.truth;
    all.reported += k.reported;
    all.matched += k.matched;
    table += fmt::format("{:<20} {:>6} {:>8} {:>7} {:>9.3f} {:>7.3f}\n", op_name(static_cast<Op>(op)),
                         k.truth, k.reported, k.matched, ratio(k.matched, k.reported),
                         ratio(k.matched, k.truth));
  }
  table += fmt::format("{:<20} {:>6} {:>8} {:>7} {:>9.3f} {:>7.3f}\n", "all", all.truth,
                       all.reported, all.matched, ratio(all.matched, all.reported),
                       ratio(all.matched, all.truth));
  std::string details = fmt::format("misses ({}):\n", tally.misses.size());
  for (size_t i = 0; i < tally.misses.size() && i < 20; ++i) details += "  " + tally.misses[i] + "\n";
  details += fmt::format("false reports ({}):\n", tally.false_reports.size());
  for (size_t i = 0; i < tally.false_reports.size() && i < 20; ++i) {
    details += "  " + tally.false_reports[i] + "\n";
  }
  INFO(table << details);
  REQUIRE(all.truth > 500);
  CHECK(ratio(all.matched, all.reported) >= 0.95);
  CHECK(ratio(all.matched, all.truth) >= 0.95);
  for (int op = 0; op < kOpCount; ++op) {
    const Score& k = tally.per_op[op];
    INFO("op " << op_name(static_cast<Op>(op)));
    CHECK(k.truth > 0);  // the suite exercises every operation
    CHECK(ratio(k.matched, k.reported) >= 0.9);
    CHECK(ratio(k.matched, k.truth) >= 0.9);
  }
}

TEST_CASE("analyze: the real histories load and analyse frame by frame", "[accuracy]") {
  const std::filesystem::path histories = MESHLOG_SHARED_DIR "/data/histories";
  if (!std::filesystem::exists(histories)) {
    WARN("skipped: " << histories << " is absent");
    return;
  }
  std::filesystem::path root = std::filesystem::temp_directory_path() /
                               fmt::format("meshlog-accuracy-{}", static_cast<long>(getpid()));
  int bundles = 0;
  for (const auto& entry : std::filesystem::directory_iterator(histories)) {
    if (entry.path().extension() != ".bundle") continue;
    ++bundles;
    std::string name = entry.path().stem().string();
    INFO(name);
    std::filesystem::path dir = root / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(root);
    REQUIRE(run("git clone -q " + quote(entry.path().string()) + " " + quote(dir.string()) + " 2>&1"));
    std::string git = "git -C " + quote(dir.string()) + " ";
    // The model is the repository's one file with a model extension.
    auto files = run(git + "ls-files");
    REQUIRE(files);
    std::string path;
    std::istringstream lines(*files);
    for (std::string line; std::getline(lines, line);) {
      std::string ext = std::filesystem::path(line).extension().string();
      for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if (ext == ".stl" || ext == ".obj" || ext == ".ply" || ext == ".off") path = line;
    }
    REQUIRE_FALSE(path.empty());
    auto log = run(git + "log --format=%H --diff-filter=ACMR -- " + quote(path));  // not deletions
    REQUIRE(log);
    std::vector<std::string> commits;
    std::istringstream hashes(*log);
    for (std::string line; std::getline(hashes, line);) {
      if (!line.empty()) commits.insert(commits.begin(), line);  // oldest first
    }
    REQUIRE(commits.size() >= 2);
    std::vector<Keyframe> frames;
    for (const auto& commit : commits) {
      auto bytes = run(git + "show " + commit + ":" + quote(path));
      REQUIRE(bytes);
      LoadResult loaded = load_mesh(*bytes, path);
      INFO(commit << ": " << loaded.error);
      REQUIRE(loaded.ok());
      frames.push_back(make_keyframe(loaded.mesh));
      CHECK(!frames.back().components.empty());
    }
    Timeline timeline;
    REQUIRE_NOTHROW(timeline = analyze(frames));
    CHECK(timeline.flow_of.size() == frames.size());
  }
  std::filesystem::remove_all(root);
  CHECK(bundles > 0);
}
