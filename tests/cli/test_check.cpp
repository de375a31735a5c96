// End-to-end: `git meshlog check` alone and under a real `git bisect run`, in throwaway
// repositories.
#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>

#include "io/model_bytes.hpp"
#include "support/git_repo.hpp"
#include "support/mesh_builders.hpp"
#include "support/meshlog_runner.hpp"
#include "support/run_process.hpp"
#include "write_mesh.hpp"

using namespace meshlog;
using namespace meshlog::test;

namespace {

// Runs a program (git bisect …) in `cwd` with the built binary on PATH; may change the repository.
ProcessResult run_in(const std::string& cwd, const std::vector<std::string>& argv) {
  return run_process(argv, cwd, git_env(cwd));
}

// Six "shelf" boxes in a row that other commits move about, and one "door" box the bisect is
// about. Sizes differ enough that no two parts are copies of one another.
struct Cabinet {
  double shelf_shift[6] = {0, 0, 0, 0, 0, 0};  // x offset of each shelf
  double door_height = 1.2;
  double door_y = 0;
  bool door = true;
};

std::string cabinet(const Cabinet& c) {
  Mesh m;
  for (int i = 0; i < 6; ++i)
    append(m, box({3.0 * i + c.shelf_shift[i], 3, 0.5}, {1.0 + 0.1 * i, 0.5, 0.2 + 0.05 * i}),
           "shelf" + std::to_string(i));
  if (c.door) append(m, box({0, c.door_y, 1}, {0.8, 0.05, c.door_height}), "door");
  return write_mesh(m, "obj");
}

// 40 commits: every commit after the first moves one shelf a little (other parts change all the
// time), and commit 27 makes the door taller, which it stays.
struct BisectHistory {
  GitRepo repo;
  std::vector<std::string> commits;
  static constexpr int kBreak = 27;
  BisectHistory() {
    Cabinet c;
    for (int i = 1; i <= 40; ++i) {
      if (i > 1) c.shelf_shift[i % 6] += 0.05;
      if (i == kBreak) c.door_height = 1.5;
      repo.write("model.obj", cabinet(c));
      commits.push_back(repo.commit("version " + std::to_string(i)));
    }
  }
  const std::string& broken() const { return commits[kBreak - 1]; }
};

// Runs a whole bisect between the first and the last commit with `check_args` after
// `git meshlog check`, and returns what `git bisect run` printed.
ProcessResult bisect(const BisectHistory& h, const std::vector<std::string>& check_args) {
  const std::string& dir = h.repo.dir();
  ProcessResult start =
      run_in(dir, {"git", "bisect", "start", h.commits.back(), h.commits.front()});
  REQUIRE(start.exit_code == 0);
  std::vector<std::string> argv = {"git", "bisect", "run", "git", "meshlog", "check"};
  argv.insert(argv.end(), check_args.begin(), check_args.end());
  ProcessResult run = run_in(dir, argv);
  run_in(dir, {"git", "bisect", "reset"});
  return run;
}

}  // namespace

TEST_CASE("check: git bisect run ends on exactly the commit that broke the part", "[cli]") {
  BisectHistory h;
  SECTION("by name, --against defaulting to the revision marked good") {
    ProcessResult r = bisect(h, {"model.obj", "--part", "door"});
    INFO(r.out << r.err);
    CHECK(r.exit_code == 0);
    CHECK(contains(r.out, h.broken() + " is the first bad commit"));
  }
  SECTION("by name with an explicit --against") {
    ProcessResult r = bisect(h, {"model.obj", "--part=door", "--against", h.commits.front()});
    INFO(r.out << r.err);
    CHECK(r.exit_code == 0);
    CHECK(contains(r.out, h.broken() + " is the first bad commit"));
  }
  SECTION("by position") {
    ProcessResult r = bisect(h, {"model.obj", "--part", "@0,0,1", "--against", h.commits.front()});
    INFO(r.out << r.err);
    CHECK(r.exit_code == 0);
    CHECK(contains(r.out, h.broken() + " is the first bad commit"));
  }
}

TEST_CASE("check: verdicts for a changed, an unchanged and a missing part", "[cli]") {
  BisectHistory h;
  const std::string& dir = h.repo.dir();
  const std::string good = h.commits.front();
  // A flow id as the log up to the good revision numbers it: the six shelves, then the door.
  ProcessResult ok = git_meshlog(dir, {"check", "model.obj", "--part", "7", "--against", good,
                                       "--rev", h.commits[BisectHistory::kBreak - 2]});
  INFO(ok.out << ok.err);
  CHECK(ok.exit_code == 0);
  CHECK(contains(ok.out, "ok: part 7 \"door\" at (0, 0, 1) unchanged in "));

  ProcessResult resized = git_meshlog(
      dir, {"check", "model.obj", "--part", "door", "--against", good, "--rev", h.broken()});
  INFO(resized.out << resized.err);
  CHECK(resized.exit_code == 1);
  CHECK(contains(resized.out, "bad: part \"door\" at (0, 0, 1)"));
  CHECK(contains(resized.out, "resized"));
  CHECK(contains(resized.out, h.broken().substr(0, 7)));

  // A shelf that moved, checked at HEAD (the default --rev).
  ProcessResult moved =
      git_meshlog(dir, {"check", "model.obj", "--part", "shelf1", "--against", good});
  CHECK(moved.exit_code == 1);
  CHECK(contains(moved.out, "moved by ("));

  Cabinet c;
  c.door = false;
  h.repo.write("model.obj", cabinet(c));
  h.repo.commit("no door");
  ProcessResult missing =
      git_meshlog(dir, {"check", "model.obj", "--part", "door", "--against", good});
  CHECK(missing.exit_code == 1);
  CHECK(contains(missing.out, "\"door\" at (0, 0, 1) missing in "));
}

TEST_CASE("check: tolerances decide what counts as a change", "[cli]") {
  GitRepo repo;
  Cabinet c;
  repo.write("model.obj", cabinet(c));
  std::string good = repo.commit("good");
  c.door_y = 1e-7;  // float noise next to a model ~16 units across
  repo.write("model.obj", cabinet(c));
  std::string noise = repo.commit("noise");
  c.door_y = 0.01;
  repo.write("model.obj", cabinet(c));
  std::string nudge = repo.commit("nudge");
  auto check = [&](const std::string& rev, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"check",     "model.obj", "--part", "door",
                                     "--against", good,        "--rev",  rev};
    args.insert(args.end(), extra.begin(), extra.end());
    return git_meshlog(repo.dir(), args).exit_code;
  };
  CHECK(check(noise) == 0);
  CHECK(check(nudge) == 1);
  CHECK(check(nudge, {"--tolerance=0.01"}) == 0);
  CHECK(check(nudge, {"--tolerance", "0"}) == 1);
}

TEST_CASE("check: every part of a shared name must pass", "[cli]") {
  GitRepo repo;
  Mesh m;
  append(m, box({0, 0, 0.1}, {3, 2, 0.2}), "top");
  append(m, box({-1, 0, 1}, {0.2, 0.3, 1.6}), "leg");
  append(m, box({1, 0, 1}, {0.2, 0.3, 1.6}), "leg");
  repo.write("model.obj", write_mesh(m, "obj"));
  std::string good = repo.commit("two legs");
  Mesh moved;
  append(moved, box({0, 0, 0.1}, {3, 2, 0.2}), "top");
  append(moved, box({-1, 0, 1}, {0.2, 0.3, 1.6}), "leg");
  append(moved, box({1.3, 0, 1}, {0.2, 0.3, 1.6}), "leg");
  repo.write("model.obj", write_mesh(moved, "obj"));
  repo.commit("one leg moved");
  ProcessResult r =
      git_meshlog(repo.dir(), {"check", "model.obj", "--part", "leg", "--against", good});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK(contains(r.out, "ok: part \"leg\" at (-1, 0, 1) unchanged"));
  CHECK(contains(r.out, "bad: part \"leg\" at (1, 0, 1) moved by (0.3, 0, 0)"));
}

TEST_CASE("check: an unreadable version under test exits 125 so bisect skips it", "[cli]") {
  GitRepo repo;
  repo.write("model.obj", cabinet({}));
  std::string good = repo.commit("good");
  repo.write("model.obj", "not a model\n");
  std::string broken = repo.commit("garbage");
  repo.remove("model.obj");
  std::string gone = repo.commit("removed");
  ProcessResult bad = git_meshlog(
      repo.dir(), {"check", "model.obj", "--part", "door", "--against", good, "--rev", broken});
  CHECK(bad.exit_code == 125);
  CHECK(contains(bad.out, "skip: cannot read 'model.obj' at "));
  ProcessResult absent =
      git_meshlog(repo.dir(), {"check", "model.obj", "--part", "door", "--against", good});
  CHECK(absent.exit_code == 125);
  CHECK(contains(absent.out, "skip: 'model.obj' does not exist in HEAD"));
  (void)gone;
}

TEST_CASE("check: malformed input gives a clear message and the documented exit code", "[cli]") {
  GitRepo repo;
  repo.write("model.obj", cabinet({}));
  std::string good = repo.commit("good");
  const std::string& dir = repo.dir();
  auto run = [&](std::vector<std::string> args) {
    args.insert(args.begin(), "check");
    return git_meshlog(dir, args);
  };
  ProcessResult no_against = run({"model.obj", "--part", "door"});
  CHECK(no_against.exit_code == 129);
  CHECK(contains(no_against.err, "error: --against <rev> is required outside a bisect"));
  CHECK(contains(no_against.err, "usage: git meshlog check"));
  CHECK(run({"model.obj", "--against", good}).exit_code == 129);       // no --part
  CHECK(run({"--part", "door", "--against", good}).exit_code == 129);  // no path
  CHECK(run({"model.obj", "--part"}).exit_code == 129);                // no value
  CHECK(run({"model.obj", "--part", "door", "--against", good, "--tolerance=x"}).exit_code == 129);
  CHECK(run({"model.obj", "--part", "door", "--against", good, "--polygons=-1"}).exit_code == 129);
  CHECK(run({"model.obj", "--part", "@1,2", "--against", good}).exit_code == 129);
  CHECK(run({"model.obj", "--part", "door", "--against", good, "--bogus"}).exit_code == 129);

  ProcessResult rev = run({"model.obj", "--part", "door", "--against", "nope"});
  CHECK(rev.exit_code == 128);
  CHECK(contains(rev.err, "fatal: bad revision 'nope'"));
  ProcessResult name = run({"model.obj", "--part", "window", "--against", good});
  CHECK(name.exit_code == 128);
  CHECK(contains(name.err, "no part of 'model.obj' at " + good + " has that name; names: door"));
  ProcessResult id = run({"model.obj", "--part", "99", "--against", good});
  CHECK(id.exit_code == 128);
  CHECK(contains(id.err, "--part 99: no such part"));
  ProcessResult path = run({"other.obj", "--part", "door", "--against", good});
  CHECK(path.exit_code == 128);
  CHECK(contains(path.err, "fatal: path 'other.obj' does not exist in '" + good + "'"));
  ProcessResult help = run({"-h"});
  CHECK(help.exit_code == 0);
  CHECK(contains(help.out, "usage: git meshlog check [<options>] <path> --part <selector>"));
}

// A glTF's geometry can live in its .bin: a commit that changes only the .bin leaves the .gltf's
// blob as it was, and each revision's own .bin must be read.
TEST_CASE("check: a .gltf whose .bin changed is checked with each revision's .bin", "[cli]") {
  GitRepo repo;
  repo.write("m.gltf", instanced_gltf("tri.bin"));
  repo.write("tri.bin", triangle_buffer());
  const std::string good = repo.commit("first");
  std::string moved = triangle_buffer();
  const float x = 0.5f;
  std::memcpy(moved.data() + 12, &x, 4);  // the second corner moves from x 1 to 0.5
  repo.write("tri.bin", moved);
  repo.commit("move a corner");
  ProcessResult r = git_meshlog(repo.dir(), {"check", "m.gltf", "--part", "1", "--against", good});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK(contains(r.out, "bad: part 1"));
}
