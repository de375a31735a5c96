// End-to-end: the built git-meshlog on keyframe files given with --no-index.
#include <catch2/catch.hpp>
#include <fstream>

#include "support/git_repo.hpp"
#include "support/meshlog_runner.hpp"
#include "support/run_process.hpp"
#include "support/table_model.hpp"

using namespace meshlog::test;

namespace {

ProcessResult run_meshlog(std::vector<std::string> args) {
  args.insert(args.begin(), MESHLOG_BINARY);
  return run_process(args);
}

}  // namespace

TEST_CASE("no-index: each injected edit is reported at its step and part", "[cli]") {
  TempDir dir;
  // 0: a table; 1: one leg removed; 2: a lamp added; 3: the top lifted by 0.2; 4: top refined.
  std::vector<std::string> files = {
      write_file(dir, "0.obj", table_obj()),
      write_file(dir, "1.obj", table_obj({.drop_leg = true})),
      write_file(dir, "2.obj", table_obj({.drop_leg = true, .lamp = true})),
      write_file(dir, "3.obj", table_obj({.drop_leg = true, .lamp = true, .top_lift = 0.2})),
      write_file(dir, "4.obj",
                 table_obj({.drop_leg = true, .lamp = true, .top_lift = 0.2, .refine_top = true})),
  };
  std::vector<std::string> args = {"--no-index", "--color=never"};
  args.insert(args.end(), files.begin(), files.end());
  ProcessResult r = run_meshlog(args);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  // The deleted leg is the one at (+0.9, +0.4): its twins are not reported.
  CHECK(contains(r.out, "\"leg\" deleted after 1 version (was at (0.9, 0.4, 0.5))"));
  CHECK(contains(r.out, "\"lamp\" added at (0, 0, 1.6)"));
  CHECK(contains(r.out, "\"top\" moved by (0, 0, 0.2)"));
  CHECK(contains(r.out, "\"top\" polycount 12 → 48"));
  // Nothing else: one line per edit, so exactly four operation lines.
  size_t lines = 0;
  for (const std::string& line : split_lines(r.out)) lines += line.starts_with("    ");
  CHECK(lines == 4);
}

TEST_CASE("no-index: --format=json prints one document with the contract's fields", "[cli]") {
  TempDir dir;
  std::string a = write_file(dir, "a.obj", table_obj());
  std::string b = write_file(dir, "b.obj", table_obj({.drop_leg = true}));
  ProcessResult r = run_meshlog({"--no-index", "--format=json", a, b});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.starts_with("{\"schema\": \"git-meshlog/1\""));
  CHECK(contains(r.out, "\"frames\": [{\"index\": 0, \"name\": \"" + a + "\", \"status\": \"ok\""));
  CHECK(contains(r.out, "\"components\": 5, \"polygons\": 60"));
  CHECK(contains(r.out, "{\"frame\": 1, \"op\": \"deleted\", \"flow\": "));
  // Valid JSON, when python3 is there to say so.
  if (run_process({"sh", "-c", "command -v python3"}).exit_code == 0) {
    ProcessResult check =
        run_process({"python3", "-c", "import json,sys; json.load(sys.stdin)"}, "", {}, r.out);
    CHECK(check.exit_code == 0);
  }
}

TEST_CASE("no-index: an unreadable keyframe is reported and the rest analysed", "[cli]") {
  TempDir dir;
  std::string a = write_file(dir, "a.obj", table_obj());
  std::string bad = write_file(dir, "bad.stl", std::string("\x01\x02garbage", 9));
  std::string c = write_file(dir, "c.obj", table_obj({.lamp = true}));
  ProcessResult r = run_meshlog({"--no-index", "--color=never", a, bad, c});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.out, "frame 1 " + bad + ": unreadable: "));
  CHECK(contains(r.out, "\"lamp\" added at (0, 0, 1.6)"));
  ProcessResult j = run_meshlog({"--no-index", "--format=json", a, bad, c});
  CHECK(contains(j.out, "\"status\": \"unreadable\", \"error\": \""));
  CHECK(contains(j.out, "{\"frame\": 2, \"op\": \"added\""));
}

TEST_CASE("no-index: usage errors exit 129, missing files 128", "[cli]") {
  TempDir dir;
  std::string a = write_file(dir, "a.obj", table_obj());
  ProcessResult none = run_meshlog({"--no-index"});
  CHECK(none.exit_code == 129);
  CHECK(contains(none.err, "usage: git meshlog"));
  CHECK(run_meshlog({"--no-index", "--bogus", a}).exit_code == 129);
  CHECK(run_meshlog({"--no-index", "--alpha=2", a}).exit_code == 129);
  CHECK(run_meshlog({"--no-index", "--format=xml", a}).exit_code == 129);
  ProcessResult missing = run_meshlog({"--no-index", a, dir.dir() + "/nope.obj"});
  CHECK(missing.exit_code == 128);
  CHECK(contains(missing.err, "fatal: cannot read"));
  ProcessResult directory = run_meshlog({"--no-index", dir.dir()});
  CHECK(directory.exit_code == 128);
  CHECK(run_meshlog({"-h"}).exit_code == 0);
}

TEST_CASE("no-index: --compress merges independent steps", "[cli]") {
  TempDir dir;
  // Steps 1 and 2 touch different parts (a leg, then the lamp): one compressed step.
  std::string a = write_file(dir, "a.obj", table_obj());
  std::string b = write_file(dir, "b.obj", table_obj({.drop_leg = true}));
  std::string c = write_file(dir, "c.obj", table_obj({.drop_leg = true, .lamp = true}));
  ProcessResult r = run_meshlog({"--no-index", "--compress", "--color=never", a, b, c});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.out, "3 frames in 1 steps"));
  CHECK(contains(r.out, "step 1 " + a + " → " + c + " (2 steps)"));
  CHECK(contains(r.out, "deleted"));
  CHECK(contains(r.out, "added"));
}

TEST_CASE("no-index: the log's view options, files in the place of commits", "[cli]") {
  // Issue 11: --no-index ignored --oneline, --stat, -n, --reverse and --part.
  TempDir dir;
  std::vector<std::string> files = {
      write_file(dir, "0.obj", table_obj()),
      write_file(dir, "1.obj", table_obj({.drop_leg = true})),
      write_file(dir, "2.obj", table_obj({.drop_leg = true, .lamp = true})),
  };
  auto run = [&](std::vector<std::string> options) {
    options.insert(options.begin(), "--no-index");
    options.insert(options.end(), files.begin(), files.end());
    ProcessResult r = run_meshlog(options);
    CHECK(r.exit_code == 0);
    return r.out;
  };
  std::vector<std::string> oneline = split_lines(run({"--oneline"}));
  REQUIRE(oneline.size() == 3);
  CHECK(oneline[0] == files[2] + " (+1 part)");
  CHECK(oneline[2] == files[0] + " (first version)");
  std::vector<std::string> reverse = split_lines(run({"--oneline", "--reverse"}));
  REQUIRE(reverse.size() == 3);
  CHECK(reverse[0] == files[0] + " (first version)");
  std::vector<std::string> newest = split_lines(run({"--oneline", "-n", "1"}));
  REQUIRE(newest.size() == 1);
  CHECK(newest[0] == files[2] + " (+1 part)");  // 1.obj was read as context for the step
  CHECK(contains(run({"--stat"}), "parts 4 → 5 (+1)"));
  std::string lamp = run({"--part=lamp"});
  CHECK(contains(lamp, "\"lamp\" added"));
  CHECK_FALSE(contains(lamp, "\"leg\""));
}
