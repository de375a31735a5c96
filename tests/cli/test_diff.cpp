// End-to-end: `git meshlog diff`, on files, on `<rev>:<path>`, and as git's external diff and
// difftool.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/model_bytes.hpp"
#include "support/git_repo.hpp"
#include "support/meshlog_runner.hpp"
#include "support/run_process.hpp"
#include "support/table_model.hpp"

using namespace meshlog::test;
using meshlog::test::instanced_gltf;
using meshlog::test::triangle_buffer;

namespace {

// Runs `git-meshlog diff <args>` in `cwd` and checks that it left every file under `cwd`
// byte-identical.
ProcessResult diff(const std::string& cwd, const std::vector<std::string>& args) {
  std::vector<std::string> argv = {MESHLOG_BINARY, "diff"};
  argv.insert(argv.end(), args.begin(), args.end());
  auto before = hash_tree(cwd);
  ProcessResult r = run_process(argv, cwd, git_env(cwd));
  CHECK(hash_tree(cwd) == before);
  return r;
}

}  // namespace

TEST_CASE("diff: two files print the part operations between them", "[cli]") {
  TempDir dir;
  std::string a = write_file(dir, "a.obj", table_obj());
  std::string b = write_file(dir, "b.obj", table_obj({.lamp = true}));
  ProcessResult r = diff(dir.dir(), {"--color=never", a, b});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.out, "parts 5 → 6, polygons 60 → 380"));
  CHECK(contains(r.out, "    + part 6 \"lamp\" added at (0, 0, 1.6)"));
  CHECK(split_lines(r.out).size() == 2);

  CHECK(diff(dir.dir(), {"--exit-code", "--color=never", a, b}).exit_code == 1);
  ProcessResult same = diff(dir.dir(), {"--exit-code", "--color=never", a, a});
  CHECK(same.exit_code == 0);
  CHECK(contains(same.out, "no part changed"));

  ProcessResult json = diff(dir.dir(), {"--format=json", a, b});
  REQUIRE(json.exit_code == 0);
  CHECK(json.out.starts_with("{\"schema\": \"git-meshlog/1\""));
  CHECK(count(json.out, "\"status\": \"ok\"") == 2);
  CHECK(contains(json.out, "\"op\": \"added\""));
}

TEST_CASE("diff: <rev>:<path> reads versions from the object database", "[cli]") {
  GitRepo repo;
  table_history(repo);
  ProcessResult r = diff(repo.dir(), {"--color=never", "HEAD~2:model.obj", "HEAD~1:model.obj"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.out, "HEAD~2:model.obj → HEAD~1:model.obj: parts 5 → 4"));
  CHECK(contains(r.out, "\"leg\" deleted after 1 version (was at (0.9, 0.4, 0.5))"));

  // A revision against the work tree's file; from a subdirectory, ../ is from there.
  std::filesystem::create_directories(repo.dir() + "/sub");
  ProcessResult w = diff(repo.dir() + "/sub", {"--color=never", "HEAD~1:../model.obj",
                                               "../model.obj"});
  INFO(w.out << w.err);
  REQUIRE(w.exit_code == 0);
  CHECK(contains(w.out, "\"lamp\" added at (0, 0, 1.6)"));
}

TEST_CASE("diff: git difftool -y -t meshlog prints the part operations", "[cli]") {
  GitRepo repo;
  table_history(repo);
  repo.git("config difftool.meshlog.cmd 'git-meshlog diff --color=never \"$LOCAL\" \"$REMOTE\"'");
  auto before = hash_tree(repo.dir());
  ProcessResult r = run_process({"git", "difftool", "-y", "-t", "meshlog", "HEAD~1", "HEAD"},
                                repo.dir(), git_env(repo.dir()));
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.out, "parts 4 → 5"));
  CHECK(contains(r.out, "\"lamp\" added at (0, 0, 1.6)"));
  CHECK(hash_tree(repo.dir()) == before);
}

TEST_CASE("diff: git log -p --ext-diff with diff.external", "[cli]") {
  GitRepo repo;
  table_history(repo);
  repo.remove("model.obj");
  repo.commit("Remove the model");
  repo.git("config diff.external 'git-meshlog diff'");
  auto before = hash_tree(repo.dir());
  ProcessResult r = run_process({"git", "log", "-p", "--ext-diff", "--format=commit %s", "--",
                                 "model.obj"},
                                repo.dir(), git_env(repo.dir()));
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(hash_tree(repo.dir()) == before);
  CHECK(count(r.out, "diff --meshlog a/model.obj b/model.obj") == 4);
  CHECK(contains(r.out, "deleted file: 5 parts, 368 polygons"));
  CHECK(contains(r.out, "\"lamp\" added at (0, 0, 1.6)"));
  CHECK(contains(r.out, "\"leg\" deleted after 1 version"));
  CHECK(contains(r.out, "new file: 5 parts, 60 polygons"));
  // Newest first, each commit's operations after its subject.
  CHECK(r.out.find("deleted file") < r.out.find("\"lamp\" added"));
  // The deleted file lists every part as deleted: the leg of "Remove a leg" is the one at
  // (0.9, 0.4), which the deleted file no longer had.
  const std::string leg = "\"leg\" deleted after 1 version (was at (0.9, 0.4, 0.5))";
  CHECK(count(r.out, leg) == 1);
  CHECK(r.out.find("\"lamp\" added") < r.out.find(leg));
  CHECK(r.out.find(leg) < r.out.find("new file"));

  // GIT_EXTERNAL_DIFF against the work tree (the file staged again, the top lifted): git may pass
  // the work tree file itself rather than a temporary copy.
  repo.write("model.obj", table_obj({.drop_leg = true, .lamp = true, .top_lift = 0.2}));
  ProcessResult w = run_process({"git", "diff", "HEAD~1", "--", "model.obj"}, repo.dir(),
                                [&] {
                                  auto env = git_env(repo.dir());
                                  env.push_back("GIT_EXTERNAL_DIFF=git-meshlog diff");
                                  return env;
                                }());
  INFO(w.out << w.err);
  REQUIRE(w.exit_code == 0);
  CHECK(contains(w.out, "\"top\" moved by (0, 0, 0.2)"));
}

TEST_CASE("diff: malformed input gives a clear message and the documented exit code", "[cli]") {
  TempDir dir;
  std::string good = write_file(dir, "good.obj", table_obj());
  std::string bad = write_file(dir, "bad.obj", "v 0 0 0\nf 1 2 9\n");
  SECTION("usage errors: 129 with the usage") {
    for (auto args : std::vector<std::vector<std::string>>{
             {}, {good}, {good, good, good}, {"--frob", good, good}, {"--color=sometimes"},
             {"--format=xml", good, good}}) {
      ProcessResult r = diff(dir.dir(), args);
      CHECK(r.exit_code == 129);
      CHECK(r.err.starts_with("error: "));
      CHECK(contains(r.err, "usage: git meshlog diff [<options>] <old> <new>"));
    }
  }
  SECTION("a missing file is fatal") {
    ProcessResult r = diff(dir.dir(), {good, dir.dir() + "/missing.obj"});
    CHECK(r.exit_code == 128);
    CHECK(contains(r.err, "fatal: cannot read"));
  }
  SECTION("a file that is not a model is reported, exit 0, in the two-file form too") {
    // Issue 11: difftool calls `diff old new`, and a fatal exit stopped the whole difftool run.
    ProcessResult r = diff(dir.dir(), {good, bad});
    CHECK(r.exit_code == 0);
    CHECK(contains(r.out, "unreadable " + bad + ": obj: "));
    ProcessResult json = diff(dir.dir(), {"--format=json", good, bad});
    CHECK(json.exit_code == 0);
    CHECK(contains(json.out, "\"status\": \"unreadable\""));
  }
  SECTION("in the external-diff form it is printed, exit 0, so git goes on") {
    ProcessResult r = diff(dir.dir(), {"model.obj", good, "1111", "100644", bad, "2222", "100644"});
    CHECK(r.exit_code == 0);
    CHECK(contains(r.out, "diff --meshlog a/model.obj b/model.obj"));
    CHECK(contains(r.out, "unreadable b/model.obj: "));
  }
  SECTION("<rev>:<path> outside a repository, with a bad revision or a missing path") {
    ProcessResult outside = diff(dir.dir(), {"HEAD:model.obj", good});
    CHECK(outside.exit_code == 128);
    CHECK(contains(outside.err, "fatal: not a git repository"));
    GitRepo repo;
    table_history(repo);
    ProcessResult rev = diff(repo.dir(), {"nope:model.obj", "HEAD:model.obj"});
    CHECK(rev.exit_code == 128);
    CHECK(contains(rev.err, "fatal: bad revision 'nope'"));
    ProcessResult path = diff(repo.dir(), {"HEAD:other.obj", "HEAD:model.obj"});
    CHECK(path.exit_code == 128);
    CHECK(contains(path.err, "fatal: path 'other.obj' does not exist in 'HEAD'"));
    ProcessResult index = diff(repo.dir(), {":model.obj", "HEAD:model.obj"});
    CHECK(index.exit_code == 128);
    CHECK(contains(index.err, "the index is not supported"));
  }
}

TEST_CASE("diff: /dev/null is an empty model, so every part is added or deleted", "[cli]") {
  // Issue 11: `git difftool -t meshlog` on a commit that adds a model calls
  // `diff /dev/null new.obj`, which was "fatal: '/dev/null' is unreadable".
  TempDir dir;
  std::string table = write_file(dir, "table.obj", table_obj());
  ProcessResult add = diff(dir.dir(), {"/dev/null", table});
  INFO(add.out << add.err);
  CHECK(add.exit_code == 0);
  CHECK(contains(add.out, "new file: 5 parts, 60 polygons"));
  CHECK(count(add.out, " added at ") == 5);
  ProcessResult del = diff(dir.dir(), {"--exit-code", table, "/dev/null"});
  INFO(del.out << del.err);
  CHECK(del.exit_code == 1);
  CHECK(count(del.out, " deleted after ") == 5);
  CHECK(diff(dir.dir(), {"/dev/null", "/dev/null"}).exit_code == 129);
}

TEST_CASE("diff: difftool on a commit that adds a model, through the real git", "[cli]") {
  GitRepo repo;
  repo.write("first.obj", table_obj());
  repo.commit("first");
  repo.write("model.obj", table_obj({.lamp = true}));
  repo.commit("add the model");
  ProcessResult r =
      run_process({"git", "-c", "difftool.meshlog.cmd=git-meshlog diff \"$LOCAL\" \"$REMOTE\"",
                   "difftool", "--no-prompt", "-t", "meshlog", "HEAD~1", "HEAD", "--", "model.obj"},
                  repo.dir(), git_env(repo.dir()));
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(count(r.out, " added at ") == 6);
}

TEST_CASE("diff: <rev>:<path> of a .gltf reads its .bin from the same commit's tree", "[cli]") {
  GitRepo repo;
  repo.write("m.gltf", instanced_gltf("tri.bin"));
  repo.write("tri.bin", triangle_buffer());
  repo.commit("first");
  std::string moved = triangle_buffer();
  for (size_t i = 0; i < 4; ++i) moved[i] = 0;  // x of the first corner: 0 -> 0, same bytes
  float x = 0.5f;
  std::memcpy(moved.data() + 12, &x, 4);  // the second corner moves from x 1 to 0.5
  repo.write("tri.bin", moved);
  repo.commit("move a corner");
  ProcessResult r = diff(repo.dir(), {"HEAD~1:m.gltf", "HEAD:m.gltf"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(contains(r.out, "parts 2 → 2"));
  CHECK_FALSE(contains(r.out, "no part changed"));
  // On disk, the .bin beside the file; one outside its folder is never read.
  TempDir dir;
  write_file(dir, "tri.bin", triangle_buffer());
  std::string inside = write_file(dir, "m.gltf", instanced_gltf("tri.bin"));
  std::filesystem::create_directory(dir.dir() + "/sub");
  std::string outside = write_file(dir, "sub/m.gltf", instanced_gltf("../tri.bin"));
  ProcessResult ok = diff(dir.dir(), {inside, inside});
  CHECK(contains(ok.out, "parts 2 → 2"));
  ProcessResult refused = diff(dir.dir(), {inside, outside});
  CHECK(refused.exit_code == 0);
  CHECK(contains(refused.out, "unreadable"));
}
