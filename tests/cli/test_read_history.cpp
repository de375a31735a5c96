// End-to-end: models stored in Git LFS, read by every subcommand from the local LFS store
// without writing anything, with git-lfs hidden from PATH and (where it is installed) present,
// in repositories that never ran `git lfs install` and in ones that did; and `--lfs-fetch`.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>

#include "support/git_repo.hpp"
#include "support/lfs_fixture.hpp"
#include "support/meshlog_runner.hpp"
#include "support/run_process.hpp"
#include "support/table_model.hpp"
#include "util/sha256.hpp"

using namespace meshlog::test;

namespace {

namespace fs = std::filesystem;

// m.obj in Git LFS as git-lfs leaves it after `git lfs pull`: two commits of pointers (a
// table, then the same table with a lamp) and both objects in .git/lfs/objects; gone.obj is a
// pointer whose object was never fetched. Written by code, so no git-lfs is needed.
struct LfsHistory {
  GitRepo repo;
  std::string first, second;
  explicit LfsHistory(bool ran_install) {
    for (const std::string& model : {table_obj(), table_obj({.lamp = true})})
      store_lfs_object(repo.dir() + "/.git/lfs/objects", model);
    repo.write("m.obj", lfs_pointer(table_obj()));
    repo.write("gone.obj", lfs_pointer(table_obj({.drop_leg = true})));
    first = repo.commit("A table");
    repo.write("m.obj", lfs_pointer(table_obj({.lamp = true})));
    second = repo.commit("Add a lamp");
    // The textconv and external diff as `git meshlog setup` writes them (attributes in
    // .git/info, so the work tree keeps only the pointers).
    std::ofstream(repo.dir() + "/.git/info/attributes") << "*.obj diff=mesh\n";
    repo.git("config diff.mesh.textconv 'git-meshlog summary'");
    if (ran_install) run_git_lfs_install(repo);
  }
};

// Every read-only command on the history, each run proving the repository byte-identical.
void read_everything(LfsHistory& h, const std::vector<std::string>& env) {
  const std::string& dir = h.repo.dir();
  ProcessResult json = git_meshlog(dir, {"--format=json", "m.obj"}, env);
  INFO(json.out << json.err);
  CHECK(json.exit_code == 0);
  CHECK(count(json.out, "\"status\": \"ok\"") == 2);  // both objects read from the store
  CHECK(contains(json.out, "\"components\": 5"));

  ProcessResult oneline = git_meshlog(dir, {"--color=never", "--oneline", "m.obj"}, env);
  CHECK(contains(oneline.out, "Add a lamp (+1 part)"));

  // The work tree file is the pointer (never smudged): summary reads the object instead.
  ProcessResult summary = git_meshlog(dir, {"summary", "m.obj"}, env);
  CHECK(summary.exit_code == 0);
  CHECK(contains(summary.out, "part \"lamp\""));

  ProcessResult diff =
      git_meshlog(dir, {"diff", "--color=never", "HEAD~1:m.obj", "HEAD:m.obj"}, env);
  INFO(diff.out << diff.err);
  CHECK(diff.exit_code == 0);
  CHECK(contains(diff.out, "\"lamp\" added"));

  ProcessResult blame = git_meshlog(dir, {"blame", "--color=never", "m.obj"}, env);
  CHECK(blame.exit_code == 0);
  CHECK(contains(blame.out, "added " + h.second.substr(0, 7)));

  ProcessResult check =
      git_meshlog(dir, {"check", "m.obj", "--part", "top", "--against", h.first}, env);
  INFO(check.out << check.err);
  CHECK(check.exit_code == 0);

  // git runs the textconv and the external diff on temporary copies of the blobs: pointers.
  ProcessResult textconv = git_unchanged(dir, {"diff", "HEAD~1", "HEAD", "--", "m.obj"}, env);
  CHECK(contains(textconv.out, "+part \"lamp\""));
  ProcessResult external = git_unchanged(dir,
                                         {"-c", "diff.external=git-meshlog diff --color=never",
                                          "diff", "--ext-diff", "HEAD~1", "HEAD", "--", "m.obj"},
                                         env);
  INFO(external.out << external.err);
  CHECK(contains(external.out, "\"lamp\" added"));

  // The object that is not here: a marked frame with the way to fetch it, never a write.
  ProcessResult gone = git_meshlog(dir, {"--format=json", "gone.obj"}, env);
  CHECK(gone.exit_code == 0);
  CHECK(contains(gone.out, "\"status\": \"lfs-pointer\""));
  CHECK(contains(gone.out, "run `git lfs fetch` (or `git lfs pull`) to bring it here"));
  ProcessResult gone_summary = git_meshlog(dir, {"summary", "gone.obj"}, env);
  CHECK(gone_summary.exit_code == 0);
  std::string oid = meshlog::sha256_hex(table_obj({.drop_leg = true}));
  CHECK(
      gone_summary.out.starts_with("lfs-pointer: a Git LFS pointer (object " + oid.substr(0, 12)));
  // An unreadable side is reported with exit 0, so that git's difftool goes on (issue 11).
  ProcessResult gone_diff = git_meshlog(dir, {"diff", "HEAD:gone.obj", "HEAD:m.obj"}, env);
  CHECK(gone_diff.exit_code == 0);
  CHECK(contains(gone_diff.out, "lfs-pointer HEAD:gone.obj: a Git LFS pointer (object "));
}

}  // namespace

TEST_CASE("resolve_lfs: every command reads the store and writes nothing, git-lfs hidden",
          "[cli]") {
  for (bool ran_install : {false, true}) {
    INFO("ran git lfs install: " << ran_install);
    LfsHistory h(ran_install);
    read_everything(h, {env_without_git_lfs()});
    // Asked to fetch without git-lfs: a warning, the frame stays marked, nothing written.
    ProcessResult fetch = git_meshlog(h.repo.dir(), {"--lfs-fetch", "--format=json", "gone.obj"},
                                      {env_without_git_lfs()});
    CHECK(fetch.exit_code == 0);
    CHECK(contains(fetch.err, "warning: `git lfs fetch` exited with 1"));
    CHECK(contains(fetch.out, "\"status\": \"lfs-pointer\""));
  }
}

TEST_CASE("resolve_lfs: every command reads the store and writes nothing, git-lfs present",
          "[cli]") {
  if (!git_lfs_installed()) {
    WARN("git-lfs is not installed (scripts/install-deps.sh installs it): skipped");
    return;
  }
  for (bool ran_install : {false, true}) {
    INFO("ran git lfs install: " << ran_install);
    LfsHistory h(ran_install);
    read_everything(h, {});
  }
}

TEST_CASE("resolve_lfs: a linked worktree reads the store of the common git dir", "[cli]") {
  LfsHistory h(false);
  TempDir outside;
  std::string linked = outside.dir() + "/linked";
  h.repo.git("worktree add -q " + shell_quote(linked));
  auto before = hash_tree(h.repo.dir());
  ProcessResult r = git_meshlog(linked, {"--format=json", "m.obj"}, {env_without_git_lfs()});
  INFO(r.out << r.err);
  CHECK(count(r.out, "\"status\": \"ok\"") == 2);
  CHECK(hash_tree(h.repo.dir()) == before);
}

namespace {

// The files under `dir` that are new or changed since `before`.
std::set<std::string> changed_files(const std::string& dir,
                                    const std::vector<std::pair<std::string, uint64_t>>& before) {
  std::set<std::pair<std::string, uint64_t>> old(before.begin(), before.end());
  std::set<std::string> out;
  for (const auto& file : hash_tree(dir))
    if (!old.count(file)) out.insert(file.first);
  return out;
}

std::string object_file(const std::string& content) {
  std::string oid = meshlog::sha256_hex(content);
  return ".git/lfs/objects/" + oid.substr(0, 2) + "/" + oid.substr(2, 2) + "/" + oid;
}

}  // namespace

TEST_CASE("fetch_lfs_objects: --lfs-fetch brings exactly the objects read, into the store only",
          "[cli]") {
  if (!git_lfs_installed()) {
    WARN("git-lfs is not installed (scripts/install-deps.sh installs it): skipped");
    return;
  }
  // A real LFS history: the origin tracks *.obj through git-lfs's filter; a clone made without
  // that filter (isolated from the user's config) has the pointers and an empty store, and
  // fetches from the origin's store through git-lfs's file transfer.
  GitRepo origin;
  origin.git("lfs install --local >/dev/null");
  origin.git("lfs track '*.obj' >/dev/null");
  std::vector<std::string> versions = {table_obj(), table_obj({.lamp = true}),
                                       table_obj({.drop_leg = true, .lamp = true})};
  std::vector<std::string> commits;
  for (const std::string& v : versions) {
    origin.write("m.obj", v);
    commits.push_back(origin.commit("version"));
  }
  origin.write("other.obj", table_obj({.top_lift = 1}));
  origin.commit("another model");
  GitRepo clone(origin.dir());
  const std::string& dir = clone.dir();
  REQUIRE(!fs::exists(dir + "/.git/lfs"));
  std::ifstream config_in(dir + "/.git/config");
  std::string config((std::istreambuf_iterator<char>(config_in)), {});

  // -n 1 reads the newest version and the one before it: those two objects, nothing else.
  auto before = hash_tree(dir);
  ProcessResult r = run_process(
      {"git", "meshlog", "--lfs-fetch", "-n", "1", "--format=json", "m.obj"}, dir, git_env(dir));
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(count(r.out, "\"status\": \"ok\"") == 2);
  CHECK(contains(r.err, "Fetching the Git LFS objects of 2 versions with `git lfs fetch`"));
  // git-lfs records its repository format in .git/config the first time it runs in a
  // repository; that line and the store are all that changed: no hooks, no index, no work tree.
  CHECK(changed_files(dir, before) ==
        std::set<std::string>{".git/config", object_file(versions[1]), object_file(versions[2])});
  std::ifstream config_after_in(dir + "/.git/config");
  CHECK(std::string((std::istreambuf_iterator<char>(config_after_in)), {}) ==
        config + "[lfs]\n\trepositoryformatversion = 0\n");
  CHECK(!fs::exists(dir + "/.git/hooks/pre-push"));

  // Read again without fetching: the objects are in the store now.
  ProcessResult again = git_meshlog(dir, {"--format=json", "-n", "1", "m.obj"});
  CHECK(count(again.out, "\"status\": \"ok\"") == 2);

  // diff fetches its <rev>:<path> versions; only the first one is still missing.
  before = hash_tree(dir);
  ProcessResult diff = run_process({"git", "meshlog", "diff", "--lfs-fetch", "--color=never",
                                    commits[0] + ":m.obj", "HEAD:m.obj"},
                                   dir, git_env(dir));
  INFO(diff.out << diff.err);
  CHECK(diff.exit_code == 0);
  CHECK(contains(diff.out, "\"lamp\" added"));
  CHECK(changed_files(dir, before) == std::set<std::string>{object_file(versions[0])});

  // meshlog.lfsFetch=true does the same for blame and check; other.obj is never fetched.
  fs::remove_all(dir + "/.git/lfs/objects");
  clone.git("config meshlog.lfsFetch true");
  before = hash_tree(dir);
  ProcessResult blame = run_process({"git", "meshlog", "blame", "m.obj"}, dir, git_env(dir));
  CHECK(blame.exit_code == 0);
  ProcessResult check =
      run_process({"git", "meshlog", "check", "m.obj", "--part", "top", "--against", commits[0]},
                  dir, git_env(dir));
  CHECK(check.exit_code == 0);
  CHECK(changed_files(dir, before) == std::set<std::string>{object_file(versions[0]),
                                                            object_file(versions[1]),
                                                            object_file(versions[2])});
  // --no-lfs-fetch overrides the setting: nothing runs, nothing changes.
  fs::remove_all(dir + "/.git/lfs/objects");
  ProcessResult no = git_meshlog(dir, {"--no-lfs-fetch", "--format=json", "m.obj"});
  CHECK(count(no.out, "\"status\": \"lfs-pointer\"") == 3);
}
