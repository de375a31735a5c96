// End-to-end: `git meshlog <path>` over history as git records it — branches and merges,
// shallow and partial clones, a file deleted and added back — checked against the real git.
#include <catch2/catch.hpp>
#include <filesystem>

#include "support/git_repo.hpp"
#include "support/meshlog_runner.hpp"
#include "support/run_process.hpp"
#include "support/shared_histories.hpp"
#include "support/table_model.hpp"

using namespace meshlog::test;

namespace {

// The short ids git-meshlog --oneline prints, in its order.
std::vector<std::string> shown_ids(const std::string& oneline) {
  std::vector<std::string> ids;
  for (const std::string& line : split_lines(oneline)) ids.push_back(line.substr(0, line.find(' ')));
  return ids;
}

// What `git log <flags> -- <path>` lists, as short ids, newest first.
std::vector<std::string> git_log_ids(GitRepo& repo, const std::string& flags,
                                     const std::string& path) {
  return split_lines(repo.git("log --format=%h " + flags + " -- " + shell_quote(path)));
}

// `git meshlog --oneline [flag] <path>`, checked to succeed and to list exactly the commits
// `git log [flag] -- <path>` lists, in its order; its output.
std::string oneline_as_git_log(GitRepo& repo, const std::string& flag, const std::string& path) {
  std::vector<std::string> args = {"--color=never", "--oneline"};
  if (!flag.empty()) args.push_back(flag);
  args.push_back(path);
  ProcessResult r = git_meshlog(repo.dir(), args);
  INFO(flag << "\n" << r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(shown_ids(r.out) == git_log_ids(repo, flag, path));
  return r.out;
}

// The oneline entry of the commit with this subject.
std::string line_of(const std::string& oneline, const std::string& subject) {
  for (const std::string& line : split_lines(oneline))
    if (contains(line, " " + subject + " (")) return line;
  return "";
}

// A table on main and one edit on each of two branches that touch different parts in different
// lines of the OBJ text (the top's vertices; the lamp appended at the end), so git merges them
// without a conflict: the merge holds both edits and differs from both parents.
void branches_and_merge(GitRepo& repo) {
  repo.write("m.obj", table_obj());
  repo.commit("Table");
  repo.git("checkout -q -b side");
  repo.write("m.obj", table_obj({.lamp = true}));
  repo.commit("Lamp on the side");
  repo.git("checkout -q main");
  repo.write("m.obj", table_obj({.top_lift = 0.25}));
  repo.commit("Lift the top");
  repo.git("merge -q --no-ff -m 'Merge side' side");
}

}  // namespace

TEST_CASE("log: two branches edit different parts, each step is against its own parent",
          "[cli][history]") {
  GitRepo repo;
  branches_and_merge(repo);
  REQUIRE(repo.git("show -s --format=%p HEAD").find(' ') != std::string::npos);  // a merge
  auto before = hash_tree(repo.dir());

  // Exactly the commits git log lists, in its order.
  const std::string out = oneline_as_git_log(repo, "", "m.obj");
  // The side commit is compared with the table it branched from, not with "Lift the top" that
  // comes before it in the log: it only added the lamp.
  CHECK(line_of(out, "Lamp on the side").ends_with("(+1 part)"));
  CHECK(line_of(out, "Lift the top").ends_with("(1 moved)"));
  // The merge's step is from its first parent (the lifted top): the lamp came in.
  CHECK(line_of(out, "Merge side").ends_with("(merge; +1 part)"));

  CHECK(!contains(oneline_as_git_log(repo, "--first-parent", "m.obj"), "Lamp on the side"));
  oneline_as_git_log(repo, "--full-history", "m.obj");

  // The full log names the merge's parents as git log does.
  std::string lifted = repo.git("log -1 --format=%h main^1");
  std::string lamp = repo.git("log -1 --format=%h side");
  ProcessResult text = git_meshlog(repo.dir(), {"--color=never", "m.obj"});
  CHECK(contains(text.out, "    Merge: " + lifted.substr(0, lifted.size() - 1) + " " +
                               lamp.substr(0, lamp.size() - 1) + "\n"));

  // -n 2: the version read before the window is the side's, not Lift's parent; Lift's step is
  // then not read, and it says so instead of calling itself the first version.
  ProcessResult two = git_meshlog(repo.dir(), {"--color=never", "--oneline", "-n", "2", "m.obj"});
  CHECK(split_lines(two.out).size() == 2);
  CHECK(line_of(two.out, "Merge side").ends_with("(merge; +1 part)"));
  CHECK(line_of(two.out, "Lift the top").ends_with("(oldest version in the range: no step into it was read)"));

  // --graph draws git's own graph: every line begins as `git log --graph --oneline` prints it
  // (git's subject, then our counts), the lines between commits ("|\\", "|/") as they are.
  ProcessResult graph =
      git_meshlog(repo.dir(), {"--color=never", "--oneline", "--graph", "m.obj"});
  std::vector<std::string> ours = split_lines(graph.out);
  std::vector<std::string> gits =
      split_lines(repo.git("log --graph --oneline --color=never -- m.obj"));
  REQUIRE(ours.size() == gits.size());
  CHECK(ours.size() == 6);
  for (size_t i = 0; i < ours.size(); ++i) {
    std::string git_line = gits[i];
    while (!git_line.empty() && git_line.back() == ' ') git_line.pop_back();
    CHECK(ours[i].starts_with(git_line));
  }
  CHECK(ours[0].ends_with("Merge side (merge; +1 part)"));
  ProcessResult full_graph = git_meshlog(repo.dir(), {"--color=never", "--graph", "m.obj"});
  CHECK(contains(full_graph.out, "|\\      Merge: "));
  ProcessResult reversed =
      git_meshlog(repo.dir(), {"--color=never", "--graph", "--reverse", "m.obj"});
  CHECK(reversed.exit_code == 129);
  CHECK(contains(reversed.err, "options '--reverse' and '--graph' cannot be used together"));

  // JSON: oldest first (Table 0, then 1 and 2 on the two lines, the merge 3) with the parents'
  // indices; the lamp is one flow on the side branch and after the merge.
  ProcessResult json = git_meshlog(repo.dir(), {"--format=json", "m.obj"});
  INFO(json.out);
  CHECK(count(json.out, "\"parents\": [0]") == 2);
  // The first parent (the lifted top, frame 2: committed after the lamp) comes first.
  CHECK(contains(json.out, "\"merge\": true, \"parents\": [2, 1]"));
  CHECK(count(json.out, "\"name\": \"lamp\"") == 1);
  CHECK(count(json.out, "\"name\": \"top\"") == 1);
  CHECK(hash_tree(repo.dir()) == before);
}

TEST_CASE("log: an octopus merge lists and steps like git log", "[cli][history]") {
  GitRepo repo;
  repo.write("m.obj", table_obj());
  repo.commit("Table");
  repo.git("checkout -q -b lamp");
  repo.write("m.obj", table_obj({.lamp = true}));
  repo.commit("Lamp");
  repo.git("checkout -q -b lift main");
  repo.write("m.obj", table_obj({.top_lift = 0.25}));
  repo.commit("Lift");
  repo.git("checkout -q -b notes main");
  repo.write("notes.txt", "notes\n");
  repo.commit("Notes");
  repo.git("checkout -q main");
  repo.git("merge -q --no-ff -m Octopus lamp lift notes");
  REQUIRE(split_lines(repo.git("show -s --format='%p%n' HEAD")).front().size() > 20);

  const std::string out = oneline_as_git_log(repo, "", "m.obj");
  CHECK(line_of(out, "Lamp").ends_with("(+1 part)"));
  CHECK(line_of(out, "Lift").ends_with("(1 moved)"));
  // Against the first parent (the table): the lamp came in and the top went up.
  CHECK(line_of(out, "Octopus").ends_with("(merge; +1 part, 1 moved)"));
  oneline_as_git_log(repo, "--first-parent", "m.obj");
  // The notes branch never touched the file: it is not a parent in the graph.
  ProcessResult json = git_meshlog(repo.dir(), {"--format=json", "m.obj"});
  CHECK(count(json.out, "\"merge\": true, \"parents\": [") == 1);
  CHECK(contains(json.out, "\"merge\": true, \"parents\": [0, 1, 2]"));
}

TEST_CASE("log: a merge that takes one side is not shown, as in git log", "[cli][history]") {
  GitRepo repo;
  repo.write("m.obj", table_obj());
  repo.commit("Table");
  repo.git("checkout -q -b side");
  repo.write("m.obj", table_obj({.lamp = true}));
  repo.commit("Lamp on the side");
  repo.git("checkout -q main");
  repo.write("m.obj", table_obj({.drop_leg = true}));
  repo.commit("Drop a leg");
  // The merge keeps main's file: it is TREESAME to its first parent, and git log follows only
  // that parent, so the side's commit is hidden too.
  repo.git("merge -q --no-ff -s ours -m 'Merge side, keep ours' side");

  const std::string out = oneline_as_git_log(repo, "", "m.obj");
  CHECK(split_lines(out).size() == 2);
  CHECK(!contains(out, "Merge side"));
  CHECK(line_of(out, "Drop a leg").ends_with("(-1)"));
  // --full-history follows the side too; the merge differs from the side's file, so it shows,
  // its step from the first parent: nothing changed.
  const std::string full = oneline_as_git_log(repo, "--full-history", "m.obj");
  CHECK(line_of(full, "Lamp on the side").ends_with("(+1 part)"));
  CHECK(line_of(full, "Merge side, keep ours").ends_with("(merge; no part changed)"));
}

TEST_CASE("log: a shallow clone shows the versions it has and says where history is cut",
          "[cli][history]") {
  GitRepo origin;
  origin.write("m.obj", table_obj());
  origin.commit("Table");
  origin.write("m.obj", table_obj({.lamp = true}));
  origin.commit("Lamp");
  origin.write("notes.txt", "notes\n");
  origin.commit("Notes");
  origin.write("m.obj", table_obj({.lamp = true, .top_lift = 0.25}));
  origin.commit("Lift");
  origin.write("m.obj", table_obj({.top_lift = 0.25}));
  origin.commit("No lamp");
  for (int depth : {1, 3}) {
    // file:// so that git really makes a shallow clone of the local repository.
    GitRepo clone("file://" + origin.dir(), "--depth " + std::to_string(depth));
    REQUIRE(std::filesystem::exists(clone.dir() + "/.git/shallow"));
    INFO("--depth " << depth);
    const std::string out = oneline_as_git_log(clone, "", "m.obj");
    std::vector<std::string> lines = split_lines(out);
    REQUIRE(!lines.empty());
    CHECK(contains(lines.back(), "(shallow clone: the history is cut here)"));
    CHECK(count(out, "shallow clone") == 1);
    ProcessResult json = git_meshlog(clone.dir(), {"--format=json", "m.obj"});
    CHECK(count(json.out, "\"shallow\": true") == 1);
    if (depth == 3) {
      // The commits there: Notes (the cut, holding the lamp version), Lift, No lamp.
      CHECK(lines.size() == 3);
      CHECK(line_of(out, "Lift").ends_with("(1 moved)"));
      CHECK(line_of(out, "No lamp").ends_with("(-1)"));
    }
  }
}

TEST_CASE("log: a file deleted and added back is compared with its version before",
          "[cli][history]") {
  GitRepo repo;
  repo.write("m.obj", table_obj());
  repo.commit("Table");
  repo.write("m.obj", table_obj({.lamp = true}));
  repo.commit("Lamp");
  repo.remove("m.obj");
  repo.commit("Remove the table");
  repo.write("m.obj", table_obj({.lamp = true}));
  repo.commit("Bring the table back");

  ProcessResult r = git_meshlog(repo.dir(), {"--color=never", "m.obj"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  std::string lamp = repo.git("log -1 --format=%h HEAD~2");
  lamp.pop_back();
  CHECK(contains(r.out, "file added again: compared with its version in " + lamp));
  // Every part came back unchanged: none is "added" after the deletion; only the lamp's own
  // commit added one.
  CHECK(count(r.out, " added at ") == 1);
  ProcessResult one = git_meshlog(repo.dir(), {"--color=never", "--oneline", "m.obj"});
  CHECK(line_of(one.out, "Bring the table back").ends_with("; no part changed)"));
  CHECK(line_of(one.out, "Remove the table").ends_with("(file deleted)"));
  // JSON keeps the deleted frame; the re-added one steps from frame 1 across it.
  ProcessResult json = git_meshlog(repo.dir(), {"--format=json", "m.obj"});
  CHECK(contains(json.out, "\"status\": \"deleted\""));
  CHECK(contains(json.out, "\"parents\": [2], \"step_from\": 1, \"readded\": true"));
}

TEST_CASE("log: a blob-less partial clone fetches its versions once, or marks them missing",
          "[cli][history]") {
  std::filesystem::path bundle = shared_histories() / "snappy-heated-bed.bundle";
  if (!std::filesystem::exists(bundle)) {
    WARN("no shared history " << bundle << ": skipped");
    return;
  }
  GitRepo origin(bundle.string());
  origin.git("config uploadpack.allowFilter true");
  const std::string path = "heated_bed_support_parts.stl";
  const size_t versions = git_log_ids(origin, "", path).size();
  REQUIRE(versions > 10);
  const std::string url = "file://" + origin.dir();
  {
    GitRepo partial(url, "--filter=blob:none --no-checkout");
    REQUIRE(partial.git("config remote.origin.promisor") == "true\n");
    // The one write a read-only command may make: git's own fetch into the object store.
    ProcessResult r = run_process({"git", "meshlog", "--format=json", path}, partial.dir(),
                                  git_env(partial.dir()));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(contains(r.err, "missing versions of the file from the promisor remote 'origin'"));
    CHECK(count(r.out, "\"status\": \"ok\"") == versions);
    // Everything is here now: a second run fetches nothing and writes nothing.
    ProcessResult again = git_meshlog(partial.dir(), {"--oneline", path});
    CHECK(again.exit_code == 0);
    CHECK(!contains(again.err, "Fetching"));
    CHECK(split_lines(again.out).size() == versions);
  }
  GitRepo partial(url, "--filter=blob:none --no-checkout");
  // The two newest versions are fetched while the origin is there; then it goes away.
  std::string newest;
  for (const std::string& commit :
       split_lines(partial.git("log -2 --format=%H -- " + shell_quote(path))))
    newest += partial.git("rev-parse " + commit + ":" + shell_quote(path));
  partial.git("-c fetch.negotiationAlgorithm=noop fetch -q origin --no-tags --no-write-fetch-head "
              "--filter=blob:none --stdin <<'EOF'\n" + newest + "EOF\n");
  std::filesystem::rename(origin.dir(), origin.dir() + ".gone");
  ProcessResult r = run_process({"git", "meshlog", "--format=json", path}, partial.dir(),
                                git_env(partial.dir()));
  std::filesystem::rename(origin.dir() + ".gone", origin.dir());
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(contains(r.err, "could not be fetched; they are marked missing"));
  // Versions that share a blob with the two fetched ones (a revert) are here too.
  const size_t ok = count(r.out, "\"status\": \"ok\""),
               missing = count(r.out, "\"status\": \"missing\"");
  CHECK(ok >= 2);
  CHECK(missing > versions / 2);
  CHECK(ok + missing == versions);
  CHECK(contains(r.out, "is not in this partial clone"));
  // The two versions that are here are analysed: the newest step has its events.
  CHECK(contains(r.out, "\"step_from\": " + std::to_string(versions - 2)));
}

TEST_CASE("log: a version whose blob is gone from a copied repository is a missing frame",
          "[cli][history]") {
  GitRepo repo;
  repo.write("m.obj", table_obj());
  repo.commit("Table");
  repo.write("m.obj", table_obj({.lamp = true}));
  repo.commit("Lamp");
  repo.write("m.obj", table_obj({.lamp = true, .top_lift = 0.25}));
  repo.commit("Lift");
  // A broken snapshot: the middle version's loose blob is deleted (no promisor to ask).
  std::string blob = repo.git("rev-parse HEAD~1:m.obj");
  blob.pop_back();
  std::filesystem::remove(repo.dir() + "/.git/objects/" + blob.substr(0, 2) + "/" + blob.substr(2));

  ProcessResult r = git_meshlog(repo.dir(), {"--color=never", "--oneline", "m.obj"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(contains(line_of(r.out, "Lamp"), "(missing: blob " + blob.substr(0, 12) +
                                             " is not in the repository (`git fsck`"));
  // The others are analysed, the newest step across the missing one: the lamp and the lift.
  CHECK(line_of(r.out, "Lift").ends_with("(+1 part, 1 moved)"));
  ProcessResult json = git_meshlog(repo.dir(), {"--format=json", "m.obj"});
  CHECK(count(json.out, "\"status\": \"missing\"") == 1);
}
