// End-to-end: `git meshlog summary <file>`, alone and as git's textconv driver.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "support/git_repo.hpp"
#include "support/meshlog_runner.hpp"
#include "support/run_process.hpp"
#include "support/table_model.hpp"

using namespace meshlog::test;

namespace {

ProcessResult summary(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {MESHLOG_BINARY, "summary"};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_process(argv);
}

// The changed lines of a unified diff (`-x` / `+x`, not the `---` / `+++` file headers).
std::vector<std::string> changed_lines(const std::string& diff) {
  std::vector<std::string> out;
  for (const std::string& line : split_lines(diff)) {
    if (line.starts_with("---") || line.starts_with("+++")) continue;
    if (line.starts_with("-") || line.starts_with("+")) out.push_back(line);
  }
  return out;
}

}  // namespace

TEST_CASE("summary: a header, then one sorted line per part", "[cli]") {
  TempDir dir;
  ProcessResult r = summary({write_file(dir, "table.obj", table_obj({.lamp = true}))});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  std::vector<std::string> lines = split_lines(r.out);
  REQUIRE(lines.size() == 4 + 6);
  CHECK(lines[0] == "format obj");
  CHECK(lines[1] == "parts 6");
  CHECK(lines[2] == "polygons 380");
  CHECK(lines[3].starts_with("bounding box ("));
  CHECK(std::is_sorted(lines.begin() + 4, lines.end()));
  // Rounded to the model size: the legs' float centroids print as the numbers they were built at.
  // The box is the axis-aligned one a user measures, x × y × z (the legs are 0.1 × 0.12 × 1 tall
  // boxes), not the PCA box's sorted sides.
  CHECK(contains(r.out, "part \"leg\": 12 polygons, centroid (0.9, 0.4, 0.5), box 0.1 × 0.12 × 1"));
  CHECK(contains(r.out, "part \"lamp\": "));
  CHECK(contains(r.out, "centroid (0, 0, 1.6)"));
}

TEST_CASE("summary: reordering the parts in the file changes no line", "[cli]") {
  TempDir dir;
  // The same table with its `o` blocks in reverse order and the faces of each block reversed, so
  // the parts (the legs, too) come in another order: the sort is what keeps the lines stable.
  // write_obj puts every `v` first and the faces index that global list, so they stay valid.
  std::string obj = table_obj();
  std::string header;
  std::vector<std::vector<std::string>> blocks;  // `o` line, then its faces
  for (const std::string& line : split_lines(obj)) {
    if (line.starts_with("o ")) blocks.emplace_back();
    if (blocks.empty()) header += line + "\n";
    else blocks.back().push_back(line);
  }
  REQUIRE(blocks.size() == 2);  // "top", then the four "leg"s
  std::string reordered = header;
  for (auto block = blocks.rbegin(); block != blocks.rend(); ++block) {
    reordered += block->front() + "\n";
    for (auto line = block->rbegin(); line + 1 != block->rend(); ++line) reordered += *line + "\n";
  }
  ProcessResult a = summary({write_file(dir, "a.obj", obj)});
  ProcessResult b = summary({write_file(dir, "b.obj", reordered)});
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  CHECK(a.out == b.out);
}

TEST_CASE("summary: malformed input", "[cli]") {
  TempDir dir;
  SECTION("a file that is not a model is summarised as unreadable, exit 0 (git goes on)") {
    ProcessResult r = summary({write_file(dir, "bad.obj", "v 0 0 0\nf 1 2 9\n")});
    CHECK(r.exit_code == 0);
    CHECK(r.out.starts_with("unreadable: "));
    CHECK(split_lines(r.out).size() == 1);
  }
  SECTION("a missing file is fatal") {
    ProcessResult r = summary({dir.dir() + "/missing.obj"});
    CHECK(r.exit_code == 128);
    CHECK(contains(r.err, "fatal: cannot read"));
  }
  SECTION("no file, two files or an unknown option are usage errors with the usage") {
    for (auto args : std::vector<std::vector<std::string>>{{}, {"a", "b"}, {"--frob", "a"}}) {
      ProcessResult r = summary(args);
      CHECK(r.exit_code == 129);
      CHECK(r.err.starts_with("error: "));
      CHECK(contains(r.err, "usage: git meshlog summary <file>"));
    }
  }
}

TEST_CASE("summary: git diff through the textconv driver shows only the changed part's line",
          "[cli]") {
  GitRepo repo;
  repo.write(".gitattributes", "*.obj diff=mesh\n");
  repo.git("config diff.mesh.textconv 'git-meshlog summary'");
  repo.write("model.obj", table_obj());
  repo.commit("A table");
  repo.write("model.obj", table_obj({.top_lift = 0.05}));
  repo.commit("Lift the top");
  auto env = git_env(repo.dir());

  auto only_top_changed = [](const std::string& out) {
    std::vector<std::string> parts;
    for (const std::string& line : changed_lines(out))
      if (line.substr(1).starts_with("part ")) parts.push_back(line);
    REQUIRE(parts.size() == 2);
    CHECK(parts[0].starts_with("-part \"top\": 12 polygons, centroid (0, 0, 1)"));
    CHECK(parts[1].starts_with("+part \"top\": 12 polygons, centroid (0, 0, 1.05)"));
  };

  auto before = hash_tree(repo.dir());
  ProcessResult d = run_process({"git", "diff", "HEAD~1", "HEAD"}, repo.dir(), env);
  INFO(d.out << d.err);
  REQUIRE(d.exit_code == 0);
  only_top_changed(d.out);
  CHECK(hash_tree(repo.dir()) == before);  // textconv without the cache writes nothing

  ProcessResult log = run_process({"git", "log", "-p", "--format=%s", "--", "model.obj"},
                                  repo.dir(), env);
  REQUIRE(log.exit_code == 0);
  CHECK(contains(log.out, "+part \"leg\": 12 polygons"));  // the first commit adds every line
  CHECK(contains(log.out, "+part \"top\": 12 polygons, centroid (0, 0, 1.05)"));

  // cachetextconv stores the summaries under refs/notes/textconv/mesh; the second run reads them.
  repo.git("config diff.mesh.cachetextconv true");
  for (int run = 0; run < 2; ++run) {
    ProcessResult c = run_process({"git", "diff", "HEAD~1", "HEAD"}, repo.dir(), env);
    REQUIRE(c.exit_code == 0);
    only_top_changed(c.out);
  }
}
