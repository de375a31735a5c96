// End-to-end: `--html` and `--png` of the log, `--no-index` and `diff`, in throwaway
// repositories of the table model (tests/support/table_model); the page's behaviour in a browser
// is tests/browser/.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "support/git_repo.hpp"
#include "support/meshlog_runner.hpp"
#include "support/run_process.hpp"
#include "support/table_model.hpp"

using namespace meshlog::test;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The table, a leg removed, a lamp added; the last subject tries to end the page's script.
void hostile_table_history(GitRepo& repo) {
  meshlog::test::table_history(repo, "Add a lamp </script><script>alert(1)</script>");
}

}  // namespace

TEST_CASE("log --html: one page with everything inside, written outside the repository", "[cli]") {
  GitRepo repo;
  hostile_table_history(repo);
  TempDir out;
  std::string file = out.dir() + "/history.html";
  ProcessResult r = git_meshlog(repo.dir(), {"-q", "--html=" + file, "model.obj"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out == file + "\n");
  std::string page = read_text(file);
  CHECK(page.starts_with("<!DOCTYPE html>"));
  // The scripts, style and data are in the file; nothing is fetched.
  CHECK(contains(page, "class Viewer"));
  CHECK(contains(page, "function drawTimeline"));
  CHECK(contains(page, "\"schema\": \"git-meshlog/1\""));
  CHECK(contains(page, "default-src 'none'"));
  CHECK_FALSE(contains(page, "<link"));
  CHECK_FALSE(contains(page, "src=\""));
  CHECK_FALSE(contains(page, "https://"));
  // A subject cannot end the data's script element: its '<' is written \u003c.
  CHECK(count(page, "</script>") == 2);
  CHECK(contains(page, "Add a lamp \\u003c/script>"));
  // Three versions of the top, four legs (one dropped) and the lamp: each surface once.
  CHECK(count(page, "\"points\": ") == 6);

  // Without a file the page goes to stdout (here a pipe), the same page.
  ProcessResult piped = git_meshlog(repo.dir(), {"-q", "--html", "model.obj"});
  CHECK(piped.exit_code == 0);
  CHECK(piped.out == page);
  ProcessResult bad = git_meshlog(repo.dir(), {"--html=", "model.obj"});
  CHECK(bad.exit_code == 129);
  ProcessResult graph = git_meshlog(repo.dir(), {"--graph", "--html", "model.obj"});
  CHECK(graph.exit_code == 129);
}

TEST_CASE("log --png: one picture per step, named by step and commit, listed on stdout", "[cli]") {
  GitRepo repo;
  hostile_table_history(repo);
  std::string second = repo.git("rev-parse --short=7 HEAD~1");
  std::string third = repo.git("rev-parse --short=7 HEAD");
  second.pop_back();
  third.pop_back();
  TempDir out;
  std::string dir = out.dir() + "/pictures/new";  // made, parents too
  ProcessResult r = git_meshlog(repo.dir(), {"-q", "--png", dir, "model.obj"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::vector<std::string> lines = split_lines(r.out);
  REQUIRE(lines.size() == 2);  // the first version has no step
  CHECK(lines[0] == dir + "/002-" + second + ".png");
  CHECK(lines[1] == dir + "/003-" + third + ".png");
  for (const std::string& path : lines) {
    std::string png = read_text(path);
    CHECK(png.starts_with("\x89PNG\r\n\x1a\n"));
  }
  // -n 1: only the newest step, against the version before it.
  TempDir one;
  ProcessResult newest =
      git_meshlog(repo.dir(), {"-q", "-n", "1", "--png=" + one.dir(), "model.obj"});
  REQUIRE(newest.exit_code == 0);
  CHECK(split_lines(newest.out) == std::vector<std::string>{one.dir() + "/001-" + third + ".png"});
  // A folder that cannot be made is a fatal error.
  TempDir blocked;
  write_file(blocked, "file", "");
  ProcessResult no = git_meshlog(repo.dir(), {"--png=" + blocked.dir() + "/file/x", "model.obj"});
  CHECK(no.exit_code == 128);
  CHECK(contains(no.err, "fatal: cannot make the folder"));
}

TEST_CASE("pictures: --no-index --html and diff --html make pages of files on disk", "[cli]") {
  TempDir dir;
  std::string a = write_file(dir, "a.obj", table_obj());
  std::string b = write_file(dir, "b.obj", table_obj({.lamp = true}));
  TempDir out;
  ProcessResult files =
      run_process({MESHLOG_BINARY, "--no-index", "-q", "--html=" + out.dir() + "/f.html", a, b});
  INFO(files.err);
  CHECK(files.exit_code == 0);
  CHECK(contains(read_text(out.dir() + "/f.html"), "\"diff\": false"));
  ProcessResult diff =
      run_process({MESHLOG_BINARY, "diff", "--html=" + out.dir() + "/d.html", a, b});
  INFO(diff.err);
  CHECK(diff.exit_code == 0);
  CHECK(diff.out == out.dir() + "/d.html\n");
  std::string page = read_text(out.dir() + "/d.html");
  CHECK(contains(page, "\"diff\": true"));
  CHECK(count(page, "\"points\": ") == 6);  // the top, four legs, the lamp: each once
  CHECK(run_process({MESHLOG_BINARY, "diff", "--html=", a, b}).exit_code == 129);
}
