#include "git/walk_history.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>

#include "git/read_blob.hpp"
#include "support/git_repo.hpp"

namespace meshlog {
namespace {

using test::GitRepo;
using test::shell_quote;
using test::split_lines;

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) {
    text.pop_back();
  }
  return text;
}

std::vector<Version> walk(GitRepo& repo, WalkOptions options) {
  Repository opened = open_repository(repo.dir(), GitEnvironment{});
  return walk_history(opened, options);
}

WalkOptions on(const std::string& path) {
  WalkOptions options;
  options.path = path;
  return options;
}

std::vector<std::string> subjects(const std::vector<Version>& versions) {
  std::vector<std::string> out;
  for (const Version& v : versions) {
    out.push_back(v.subject);
  }
  return out;
}

// What `git log --follow` shows for the path: the count the issue requires us to match.
std::size_t git_log_count(GitRepo& repo, const std::string& path, const std::string& flags) {
  return split_lines(repo.git("log " + flags + " --format=%h -- " + shell_quote(path))).size();
}

// A model-like text file; the number makes each version's content distinct.
std::string obj(int n) {
  return "# version " + std::to_string(n) + "\nv 0 0 0\nv 1 0 0\nv 0 1 " + std::to_string(n) +
         "\nf 1 2 3\n";
}

TEST_CASE("walk_history: linear history skips commits that do not touch the file", "[git]") {
  GitRepo repo;
  std::vector<std::string> ids;
  repo.write("model.obj", obj(1));
  ids.push_back(repo.commit("add model"));
  repo.write("README", "unrelated\n");
  repo.commit("docs");  // TREESAME for model.obj: not a version
  repo.write("model.obj", obj(2));
  ids.push_back(repo.commit("second\n\nbody text is not part of the subject"));
  repo.write("other.obj", obj(9));
  repo.commit("another model");  // touches a different file only
  repo.write("model.obj", obj(3));
  ids.push_back(repo.commit("third"));

  std::vector<Version> versions = walk(repo, on("model.obj"));
  REQUIRE(versions.size() == 3);
  CHECK(versions.size() == git_log_count(repo, "model.obj", "--follow"));
  CHECK(subjects(versions) == std::vector<std::string>{"add model", "second", "third"});
  for (std::size_t i = 0; i < versions.size(); ++i) {
    const Version& v = versions[i];
    CHECK(v.commit_id == ids[i]);
    CHECK(v.short_id == ids[i].substr(0, v.short_id.size()));
    CHECK(v.short_id.size() >= 7);
    CHECK(v.kind == VersionKind::changed);
    CHECK(v.path == "model.obj");
    CHECK(v.renamed_from.empty());
    CHECK(v.blob_id == trimmed(repo.git("rev-parse " + ids[i] + ":model.obj")));
    CHECK(v.author_name == "Test Author");
    CHECK(v.author_email == "author@example.com");
    CHECK(v.author_offset == 0);
  }
  // Commits are one hour apart from 2024-01-01T00:00:00Z: the third version is commit #5.
  CHECK(versions[2].author_time == 1704067200 + 4 * 3600);
  CHECK(versions[2].commit_time == versions[2].author_time);
  Repository opened = open_repository(repo.dir(), GitEnvironment{});
  CHECK(read_blob(opened, versions[1].blob_id) == obj(2));
}

TEST_CASE("walk_history: a path typed in a subdirectory is found in history", "[git]") {
  GitRepo repo;
  repo.write("models/chair/model.obj", obj(1));
  repo.commit("add");
  repo.write("models/chair/model.obj", obj(2));
  repo.commit("edit");
  std::string cwd = repo.dir() + "/models/chair";
  Repository opened = open_repository(cwd, GitEnvironment{});
  WalkOptions options = on(repository_path(opened, cwd, "model.obj"));
  CHECK(options.path == "models/chair/model.obj");
  CHECK(walk_history(opened, options).size() == 2);
}

TEST_CASE("walk_history: a rename is followed, and not without follow", "[git]") {
  GitRepo repo;
  repo.write("old/chair.obj", obj(1));
  repo.commit("add");
  repo.move("old/chair.obj", "new/chair.obj");
  repo.commit("move");  // a pure rename: same blob, new path
  repo.write("new/chair.obj", obj(2));
  repo.commit("edit");

  std::vector<Version> followed = walk(repo, on("new/chair.obj"));
  REQUIRE(followed.size() == 3);
  CHECK(followed.size() == git_log_count(repo, "new/chair.obj", "--follow"));
  CHECK(followed[0].path == "old/chair.obj");
  CHECK(followed[0].kind == VersionKind::changed);
  CHECK(followed[1].kind == VersionKind::renamed);
  CHECK(followed[1].path == "new/chair.obj");
  CHECK(followed[1].renamed_from == "old/chair.obj");
  CHECK(followed[1].blob_id == followed[0].blob_id);
  CHECK(followed[2].kind == VersionKind::changed);

  WalkOptions no_follow = on("new/chair.obj");
  no_follow.follow = false;
  std::vector<Version> stopped = walk(repo, no_follow);
  REQUIRE(stopped.size() == 2);
  CHECK(stopped.size() == git_log_count(repo, "new/chair.obj", ""));
  CHECK(stopped[0].subject == "move");  // seen as the file's addition
  CHECK(stopped[0].kind == VersionKind::changed);
  CHECK(stopped[0].renamed_from.empty());
}

TEST_CASE("walk_history: a rename with an edit keeps following", "[git]") {
  GitRepo repo;
  // Long enough that one changed line keeps similarity above git's 50% rename threshold.
  std::string body;
  for (int i = 0; i < 40; ++i) {
    body += "v " + std::to_string(i) + " 0 0\n";
  }
  repo.write("a.obj", body);
  repo.commit("add");
  repo.move("a.obj", "b.obj");
  repo.write("b.obj", body + "f 1 2 3\n");
  repo.commit("move and edit");
  std::vector<Version> versions = walk(repo, on("b.obj"));
  REQUIRE(versions.size() == 2);
  CHECK(versions.size() == git_log_count(repo, "b.obj", "--follow"));
  CHECK(versions[1].kind == VersionKind::renamed);
  CHECK(versions[1].renamed_from == "a.obj");
  CHECK(versions[1].blob_id != versions[0].blob_id);
}

TEST_CASE("walk_history: a revert brings back the same blob id", "[git]") {
  GitRepo repo;
  repo.write("m.obj", obj(1));
  repo.commit("one");
  repo.write("m.obj", obj(2));
  std::string two = repo.commit("two");
  repo.git("revert --no-edit " + two);
  std::vector<Version> versions = walk(repo, on("m.obj"));
  REQUIRE(versions.size() == 3);
  CHECK(versions.size() == git_log_count(repo, "m.obj", "--follow"));
  CHECK(versions[2].blob_id == versions[0].blob_id);
  CHECK(versions[1].blob_id != versions[0].blob_id);
}

TEST_CASE("walk_history: delete and re-add gives a deleted version between segments", "[git]") {
  GitRepo repo;
  repo.write("m.obj", obj(1));
  repo.commit("add");
  repo.remove("m.obj");
  repo.commit("delete");
  repo.write("unrelated.txt", "x\n");
  repo.commit("unrelated");
  repo.write("m.obj", obj(2));
  repo.commit("re-add");
  std::vector<Version> versions = walk(repo, on("m.obj"));
  REQUIRE(versions.size() == 3);
  CHECK(versions.size() == git_log_count(repo, "m.obj", "--follow"));
  CHECK(versions[1].kind == VersionKind::deleted);
  CHECK(versions[1].blob_id.empty());
  CHECK(versions[1].path == "m.obj");
  CHECK(versions[1].subject == "delete");
  CHECK(versions[2].kind == VersionKind::changed);
  CHECK(!versions[2].blob_id.empty());
}

TEST_CASE("walk_history: merge of a side-branch change, first parent vs full history", "[git]") {
  GitRepo repo;
  repo.write("m.obj", obj(1));
  repo.commit("base");
  repo.git("checkout -q -b side");
  repo.write("m.obj", obj(2));
  repo.commit("side edit");
  repo.git("checkout -q main");
  repo.write("notes.txt", "main work\n");
  repo.commit("main work");
  repo.git("merge -q --no-ff side -m merge");
  repo.commit("after");  // empty commit, so the merge is not the tip

  // First parent: the merge is where main's file changed.
  WalkOptions first_parent = on("m.obj");
  first_parent.history = HistoryMode::first_parent;
  std::vector<Version> first = walk(repo, first_parent);
  CHECK(subjects(first) == std::vector<std::string>{"base", "merge"});
  CHECK(first.size() == git_log_count(repo, "m.obj", "--first-parent"));
  CHECK(first[1].merge);
  CHECK(first[1].base == first[0].commit_id);

  // git log's default: the side commit made the change; the merge took the side's blob
  // unchanged (TREESAME to that parent), so it is skipped and only that parent is followed.
  std::vector<Version> all = walk(repo, on("m.obj"));
  CHECK(subjects(all) == std::vector<std::string>{"base", "side edit"});
  CHECK(all.size() == git_log_count(repo, "m.obj", ""));
  CHECK(all[1].blob_id == first[1].blob_id);
  CHECK(all[1].parents == std::vector<std::string>{all[0].commit_id});

  // --full-history: the merge differs from its first parent's file, so it is a version too,
  // with both lines of history as parents.
  WalkOptions full = on("m.obj");
  full.history = HistoryMode::full;
  std::vector<Version> every = walk(repo, full);
  CHECK(subjects(every) == std::vector<std::string>{"base", "side edit", "merge"});
  CHECK(every.size() == git_log_count(repo, "m.obj", "--full-history"));
  CHECK(every[2].parents == std::vector<std::string>{every[0].commit_id, every[1].commit_id});
  CHECK(every[2].base == every[0].commit_id);  // main work kept base's file
}

TEST_CASE("walk_history: full history keeps a merge that made new content", "[git]") {
  GitRepo repo;
  repo.write("m.obj", "a\nb\nc\n");
  repo.commit("base");
  repo.git("checkout -q -b side");
  repo.write("m.obj", "a\nside\nc\n");
  repo.commit("side edit");
  repo.git("checkout -q main");
  repo.write("m.obj", "a\nmain\nc\n");
  repo.commit("main edit");
  // Both sides changed line 2: the merge conflicts and is resolved by hand to a third content.
  repo.git("merge -q --no-ff side >/dev/null 2>&1 || true");
  repo.write("m.obj", "a\nresolved\nc\n");
  repo.commit("resolve");
  for (HistoryMode mode : {HistoryMode::simplified, HistoryMode::full}) {
    WalkOptions options = on("m.obj");
    options.history = mode;
    std::vector<Version> all = walk(repo, options);
    REQUIRE(all.size() == 4);
    CHECK(all.front().subject == "base");
    CHECK(all.back().subject == "resolve");
    CHECK(all.size() == git_log_count(repo, "m.obj", ""));
    CHECK(all.size() == git_log_count(repo, "m.obj", "--full-history"));
  }
  WalkOptions first_parent = on("m.obj");
  first_parent.history = HistoryMode::first_parent;
  std::vector<Version> first = walk(repo, first_parent);
  CHECK(subjects(first) == std::vector<std::string>{"base", "main edit", "resolve"});
}

TEST_CASE("walk_history: revision ranges A..B, A...B, ^A and names", "[git]") {
  GitRepo repo;
  for (int i = 1; i <= 5; ++i) {
    repo.write("m.obj", obj(i));
    repo.commit("v" + std::to_string(i));
    repo.git("tag v" + std::to_string(i));
  }
  auto range = [&](std::vector<std::string> revisions) {
    WalkOptions options = on("m.obj");
    options.revisions = std::move(revisions);
    return subjects(walk(repo, options));
  };
  using List = std::vector<std::string>;
  CHECK(range({"v2..v4"}) == List{"v3", "v4"});
  CHECK(range({"v4", "^v2"}) == List{"v3", "v4"});
  CHECK(range({"v3.."}) == List{"v4", "v5"});
  CHECK(range({"v2...v4"}) == List{"v3", "v4"});
  CHECK(range({"HEAD~1"}) == List{"v1", "v2", "v3", "v4"});
  CHECK(range({"main"}) == List{"v1", "v2", "v3", "v4", "v5"});
  CHECK(range({"v4..v2"}).empty());
  CHECK(range({"^v2"}).empty());  // only exclusions select nothing, as in git
}

TEST_CASE("walk_history: symmetric difference A...B of two branches", "[git]") {
  GitRepo repo;
  repo.write("m.obj", obj(1));
  repo.commit("base");
  repo.git("checkout -q -b side");
  repo.write("m.obj", obj(2));
  repo.commit("side");
  repo.git("checkout -q main");
  repo.write("m.obj", obj(3));
  repo.commit("main");
  WalkOptions options = on("m.obj");
  options.revisions = {"main...side"};
  std::vector<std::string> got = subjects(walk(repo, options));
  std::sort(got.begin(), got.end());
  CHECK(got == std::vector<std::string>{"main", "side"});
}

TEST_CASE("walk_history: max_count and skip pick newest versions, reverse flips order", "[git]") {
  GitRepo repo;
  for (int i = 1; i <= 5; ++i) {
    repo.write("m.obj", obj(i));
    repo.commit("v" + std::to_string(i));
  }
  using List = std::vector<std::string>;
  WalkOptions options = on("m.obj");
  options.max_count = 2;
  CHECK(subjects(walk(repo, options)) == List{"v4", "v5"});
  options.skip = 1;
  CHECK(subjects(walk(repo, options)) == List{"v3", "v4"});
  options.reverse = true;
  CHECK(subjects(walk(repo, options)) == List{"v4", "v3"});
  options.max_count = 0;
  CHECK(walk(repo, options).empty());
  WalkOptions skip_all = on("m.obj");
  skip_all.skip = 10;
  CHECK(walk(repo, skip_all).empty());
}

TEST_CASE("walk_history: since and until compare committer dates inclusively", "[git]") {
  GitRepo repo;
  for (int i = 1; i <= 5; ++i) {  // commit i is at 2024-01-01T00:00Z + (i-1) hours
    repo.write("m.obj", obj(i));
    repo.commit("v" + std::to_string(i));
  }
  using List = std::vector<std::string>;
  WalkOptions options = on("m.obj");
  options.since = "2024-01-01T02:00:00Z";
  CHECK(subjects(walk(repo, options)) == List{"v3", "v4", "v5"});
  options.until = "@" + std::to_string(1704067200 + 3 * 3600);
  CHECK(subjects(walk(repo, options)) == List{"v3", "v4"});
  options.since = "2024-01-01 03:00 +0100";  // 02:00Z
  CHECK(subjects(walk(repo, options)) == List{"v3", "v4"});
  options.since = "1704067200";
  options.until = "";
  CHECK(subjects(walk(repo, options)).size() == 5);
  options.since = "2030-01-01";
  CHECK(walk(repo, options).empty());  // the file exists, just not in that window: no error
  options.since = "not a date";
  CHECK_THROWS_AS(walk(repo, options), FatalError);
}

TEST_CASE("walk_history: errors for bad revision, missing path, directory", "[git]") {
  GitRepo repo;
  repo.write("y/model.obj", obj(1));
  repo.write("z/deep/model.obj", obj(2));
  repo.commit("add");
  Repository opened = open_repository(repo.dir(), GitEnvironment{});

  auto message = [&](WalkOptions options) -> std::string {
    try {
      walk_history(opened, options);
    } catch (const FatalError& e) {
      CHECK(e.exit_code == 128);
      return e.what();
    }
    return "no error";
  };
  WalkOptions bad = on("y/model.obj");
  bad.revisions = {"nope"};
  CHECK(message(bad) == "fatal: bad revision 'nope'");
  bad.revisions = {"HEAD..nope"};
  CHECK(message(bad) == "fatal: bad revision 'HEAD..nope'");
  bad.revisions = {"^nope"};
  CHECK(message(bad) == "fatal: bad revision '^nope'");
  bad.revisions = {"HEAD^{tree}"};  // names a tree, not a commit
  CHECK(message(bad) == "fatal: bad revision 'HEAD^{tree}'");

  CHECK(message(on("x/model.obj")) ==
        "fatal: path 'x/model.obj' does not exist in 'HEAD'; did you mean 'y/model.obj' or "
        "'z/deep/model.obj'?");
  CHECK(message(on("x/unique.obj")) == "fatal: path 'x/unique.obj' does not exist in 'HEAD'");
  CHECK(message(on("z/deep")) ==
        "fatal: path 'z/deep' is a directory; give the path of one model file");
  CHECK_THROWS_AS(walk_history(opened, on("")), FatalError);
}

TEST_CASE("walk_history: an empty repository reports its unborn branch", "[git]") {
  GitRepo repo;
  Repository opened = open_repository(repo.dir(), GitEnvironment{});
  try {
    walk_history(opened, on("m.obj"));
    FAIL("expected FatalError");
  } catch (const FatalError& e) {
    CHECK(std::string(e.what()) ==
          "fatal: your current branch 'main' does not have any commits yet");
  }
}

TEST_CASE("walk_history: the repository is byte-identical after walking and reading", "[git]") {
  GitRepo repo;
  repo.write("a/m.obj", obj(1));
  repo.commit("add");
  repo.move("a/m.obj", "b/m.obj");
  repo.commit("move");
  repo.write("b/m.obj", obj(2));
  repo.write("b/m.mtl", "newmtl wood\n");
  repo.commit("edit");
  repo.write("b/m.obj", obj(3));  // staged, uncommitted work must stay as it is
  auto before = test::hash_tree(repo.dir());
  {
    Repository opened = open_repository(repo.dir(), GitEnvironment{});
    WalkOptions options = on("b/m.obj");
    for (HistoryMode mode :
         {HistoryMode::simplified, HistoryMode::first_parent, HistoryMode::full}) {
      options.history = mode;
      for (const Version& v : walk_history(opened, options)) {
        read_blob(opened, v.blob_id);
      }
    }
  }
  CHECK(test::hash_tree(repo.dir()) == before);
}

TEST_CASE("walk_history: counts match git log --follow on the shared real histories", "[git]") {
  std::filesystem::path dir = std::string(MESHLOG_SHARED_DIR) + "/data/histories";
  if (!std::filesystem::is_directory(dir)) {
    WARN("no shared histories at " << dir << ": skipped");
    return;
  }
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".bundle") {
      continue;
    }
    GitRepo repo(entry.path().string());
    Repository opened = open_repository(repo.dir(), GitEnvironment{});
    for (const std::string& file : split_lines(repo.git("ls-tree -r --name-only HEAD"))) {
      std::vector<Version> versions = walk_history(opened, on(file));
      INFO(entry.path().filename().string() << ": " << file);
      CHECK(versions.size() == git_log_count(repo, file, "--follow"));
      CHECK(versions.back().commit_id ==
            trimmed(repo.git("log -1 --format=%H -- " + shell_quote(file))));
      ++checked;
    }
  }
  CHECK(checked > 0);
}

}  // namespace
}  // namespace meshlog
