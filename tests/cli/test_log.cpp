// End-to-end: `git meshlog <path>` through the real git, in throwaway repositories.
#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>

#include "io/model_bytes.hpp"
#include "support/git_repo.hpp"
#include "support/lfs_fixture.hpp"
#include "support/meshlog_runner.hpp"
#include "support/run_process.hpp"
#include "support/table_model.hpp"

using namespace meshlog::test;

TEST_CASE("log: commits that changed the model, newest first, with their operations", "[cli]") {
  GitRepo repo;
  repo.write("model.obj", table_obj());
  repo.commit("A table");
  repo.write("README", "unrelated\n");
  repo.commit("Docs only");  // TREESAME for the model: not a keyframe
  repo.write("model.obj", table_obj({.drop_leg = true}));
  repo.commit("Remove a leg");
  repo.write("model.obj", table_obj({.drop_leg = true, .lamp = true}));
  repo.commit("Add a lamp");
  auto before = hash_tree(repo.dir());

  ProcessResult r = git_meshlog(repo.dir(), {"--color=never", "model.obj"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(!contains(r.out, "Docs only"));
  size_t lamp = r.out.find("Add a lamp"), leg = r.out.find("Remove a leg"),
         table = r.out.find("A table");
  REQUIRE(lamp != std::string::npos);
  REQUIRE(leg != std::string::npos);
  REQUIRE(table != std::string::npos);
  CHECK(lamp < leg);
  CHECK(leg < table);
  CHECK(contains(r.out, "\"lamp\" added at (0, 0, 1.6)"));
  CHECK(contains(r.out, "\"leg\" deleted after 1 version (was at (0.9, 0.4, 0.5))"));

  ProcessResult rev = git_meshlog(repo.dir(), {"--color=never", "--reverse", "model.obj"});
  CHECK(rev.out.find("A table") < rev.out.find("Add a lamp"));

  ProcessResult one = git_meshlog(repo.dir(), {"--color=never", "--oneline", "model.obj"});
  CHECK(split_lines(one.out).size() == 3);
  CHECK(contains(one.out, "Add a lamp (+1 part)"));
  CHECK(contains(one.out, "Remove a leg (-1)"));

  ProcessResult stat = git_meshlog(repo.dir(), {"--color=never", "--stat", "model.obj"});
  CHECK(contains(stat.out, "parts 4 → 5 (+1), polygons 48 → 368 (+320)"));

  ProcessResult n1 = git_meshlog(repo.dir(), {"--color=never", "--oneline", "-n", "1", "model.obj"});
  CHECK(split_lines(n1.out).size() == 1);
  // The version before the window is read too, so the newest step is complete.
  CHECK(contains(n1.out, "Add a lamp (+1 part)"));

  ProcessResult json = git_meshlog(repo.dir(), {"--format=json", "model.obj"});
  CHECK(json.out.starts_with("{\"schema\": \"git-meshlog/1\""));
  CHECK(count(json.out, "\"commit\": ") == 3);
  CHECK(contains(json.out, "\"subject\": \"Add a lamp\""));

  ProcessResult timeline = git_meshlog(repo.dir(), {"--color=never", "--timeline", "model.obj"});
  CHECK(timeline.exit_code == 0);
  CHECK(contains(timeline.out, "legend:"));

  // Every run above only read the repository.
  CHECK(hash_tree(repo.dir()) == before);
}

TEST_CASE("log: a rename, a revert, a deletion and a re-add", "[cli]") {
  GitRepo repo;
  repo.write("model.obj", table_obj());
  repo.commit("A table");
  repo.write("model.obj", table_obj({.lamp = true}));
  repo.commit("Lamp");
  repo.move("model.obj", "furniture/table.obj");
  repo.commit("Move into a folder");
  repo.write("furniture/table.obj", table_obj());
  repo.commit("Revert the lamp");
  ProcessResult r = git_meshlog(repo.dir(), {"--color=never", "furniture/table.obj"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.out, "renamed from model.obj"));
  CHECK(contains(r.out, "\"lamp\" deleted"));
  CHECK(contains(r.out, "\"lamp\" added"));
  // From a subdirectory, the path is relative to it, like git's pathspecs.
  ProcessResult sub = git_meshlog(repo.dir() + "/furniture", {"--color=never", "--oneline",
                                                              "table.obj"});
  CHECK(sub.exit_code == 0);
  CHECK(split_lines(sub.out).size() == 4);
  ProcessResult no_follow =
      git_meshlog(repo.dir(), {"--color=never", "--oneline", "--no-follow", "furniture/table.obj"});
  CHECK(split_lines(no_follow.out).size() == 2);

  repo.remove("furniture/table.obj");
  repo.commit("Remove the table");
  repo.write("furniture/table.obj", table_obj({.drop_leg = true}));
  repo.commit("A new table");
  ProcessResult again = git_meshlog(repo.dir(), {"--color=never", "furniture/table.obj"});
  INFO(again.out);
  CHECK(contains(again.out, "file deleted"));
  // The table added back is compared with the one before the deletion: only the leg is gone.
  CHECK(contains(again.out, "file added again: compared with its version in"));
  ProcessResult again_oneline =
      git_meshlog(repo.dir(), {"--color=never", "--oneline", "furniture/table.obj"});
  CHECK(contains(again_oneline.out, "A new table (file added again: compared with its version in"));
  CHECK(contains(again_oneline.out, "; -1)"));
}

TEST_CASE("log: a corrupt version is marked and the history goes on", "[cli]") {
  GitRepo repo;
  repo.write("m.stl", std::string(200, '\x07'));  // neither ASCII nor a consistent binary STL
  repo.commit("Broken export");
  repo.write("m.obj", table_obj());
  repo.commit("Unrelated");
  ProcessResult r = git_meshlog(repo.dir(), {"--color=never", "m.stl"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(contains(r.out, "unreadable: "));
}

TEST_CASE("log: an LFS pointer without git-lfs is a frame marked lfs-pointer", "[cli]") {
  GitRepo repo;
  repo.write("m.obj", table_obj());
  repo.commit("Real");
  // A pointer whose object is in no store here (the local one is empty).
  repo.write("m.obj", lfs_pointer(table_obj({.lamp = true})));
  repo.commit("Moved to LFS");
  // git-lfs hidden from PATH, and then as the machine has it: reading runs no git-lfs, so the
  // frame is the same either way, and the runner proves that nothing was written.
  for (const std::vector<std::string>& env : {std::vector<std::string>{env_without_git_lfs()},
                                             std::vector<std::string>{}}) {
    ProcessResult r = git_meshlog(repo.dir(), {"--format=json", "m.obj"}, env);
    INFO(r.out << r.err);
    CHECK(r.exit_code == 0);
    CHECK(contains(r.out, "\"status\": \"lfs-pointer\""));
    CHECK(contains(r.out, "not in the local LFS store; run `git lfs fetch`"));
    CHECK(count(r.out, "\"status\": \"ok\"") == 1);
  }
}

TEST_CASE("log: errors are one fatal line with git's exit codes", "[cli]") {
  GitRepo repo;
  repo.write("models/chair.obj", table_obj());
  repo.commit("Chair");
  TempDir outside;
  ProcessResult not_repo = git_meshlog(outside.dir(), {"model.obj"});
  CHECK(not_repo.exit_code == 128);
  CHECK(contains(not_repo.err, "not a git repository"));
  ProcessResult bad_rev = git_meshlog(repo.dir(), {"nosuchbranch", "--", "models/chair.obj"});
  CHECK(bad_rev.exit_code == 128);
  CHECK(contains(bad_rev.err, "fatal: "));
  ProcessResult missing = git_meshlog(repo.dir(), {"chair.obj"});
  CHECK(missing.exit_code == 128);
  CHECK(contains(missing.err, "models/chair.obj"));  // the suggestion
  ProcessResult directory = git_meshlog(repo.dir(), {"models"});
  CHECK(directory.exit_code == 128);
  ProcessResult typo = git_meshlog(repo.dir(), {"dif", "models/chair.obj"});
  CHECK(typo.exit_code == 128);
  CHECK(contains(typo.err, "did you mean 'git meshlog diff'?"));
  ProcessResult usage = git_meshlog(repo.dir(), {"--bogus", "models/chair.obj"});
  CHECK(usage.exit_code == 129);
  ProcessResult no_path = git_meshlog(repo.dir(), {});
  CHECK(no_path.exit_code == 129);
  ProcessResult part = git_meshlog(repo.dir(), {"--part=sofa", "models/chair.obj"});
  CHECK(part.exit_code == 128);
  CHECK(contains(part.err, "names: leg, top"));
}

TEST_CASE("log: --part keeps one part's operations", "[cli]") {
  GitRepo repo;
  repo.write("m.obj", table_obj());
  repo.commit("Table");
  repo.write("m.obj", table_obj({.drop_leg = true, .lamp = true}));
  repo.commit("Lamp, one leg less");
  ProcessResult r = git_meshlog(repo.dir(), {"--color=never", "--part=lamp", "m.obj"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.out, "\"lamp\" added"));
  CHECK(!contains(r.out, "deleted"));
  ProcessResult at = git_meshlog(repo.dir(), {"--color=never", "--part=@0,0,1.7", "m.obj"});
  CHECK(contains(at.out, "\"lamp\" added"));
  CHECK(!contains(at.out, "deleted"));
}

TEST_CASE("log: the real histories read every version git lists", "[cli]") {
  std::string dir = std::string(MESHLOG_SHARED_DIR) + "/data/histories";
  if (!std::filesystem::exists(dir)) {
    WARN("no shared data; skipped");
    return;
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".bundle") continue;
    GitRepo repo(entry.path().string());
    std::string file = split_lines(repo.git("ls-files")).at(0);
    size_t expected = split_lines(repo.git("log --follow --format=%h -- " + shell_quote(file))).size();
    ProcessResult r = git_meshlog(repo.dir(), {"--format=json", file});
    INFO(entry.path() << "\n" << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(count(r.out, "\"commit\": ") == expected);
    CHECK(count(r.out, "\"status\": \"ok\"") == expected);
  }
}

TEST_CASE("log: merges as git log shows them, --first-parent and --full-history", "[cli]") {
  GitRepo repo;
  repo.write("m.obj", table_obj());
  repo.commit("Table");
  repo.git("checkout -q -b side");
  repo.write("m.obj", table_obj({.lamp = true}));
  repo.commit("Lamp on the side branch");
  repo.git("checkout -q main");
  repo.write("notes.txt", "main moves on\n");
  repo.commit("Notes");
  repo.git("merge -q --no-ff -m 'Merge side' side");
  auto before = hash_tree(repo.dir());
  // By default, as git log: the merge took the side's file, so the side's own commit is the
  // version and the merge is not shown.
  ProcessResult simplified = git_meshlog(repo.dir(), {"--color=never", "--oneline", "m.obj"});
  INFO(simplified.out << simplified.err);
  REQUIRE(simplified.exit_code == 0);
  CHECK(split_lines(simplified.out).size() == 2);
  CHECK(contains(simplified.out, "Lamp on the side branch (+1 part)"));
  CHECK(!contains(simplified.out, "Merge side"));
  // First parents: the merge brought the lamp, so the merge commit is the version.
  ProcessResult first =
      git_meshlog(repo.dir(), {"--color=never", "--oneline", "--first-parent", "m.obj"});
  CHECK(split_lines(first.out).size() == 2);
  CHECK(contains(first.out, "Merge side (merge; +1 part)"));
  // --full-history: the merge differs from its first parent, so it is shown too, its step from
  // that parent's version.
  ProcessResult full =
      git_meshlog(repo.dir(), {"--color=never", "--oneline", "--full-history", "m.obj"});
  CHECK(split_lines(full.out).size() == 3);
  CHECK(contains(full.out, "Lamp on the side branch (+1 part)"));
  CHECK(contains(full.out, "Merge side (merge; +1 part)"));
  // Revision ranges as git takes them: side..main holds the merge and Notes; the merge took
  // the side's file, so git log lists nothing, and with first parents only the merge.
  ProcessResult range = git_meshlog(repo.dir(), {"--color=never", "--oneline", "side..main", "--",
                                                 "m.obj"});
  CHECK(range.exit_code == 0);
  CHECK(split_lines(range.out).empty());
  ProcessResult first_range = git_meshlog(
      repo.dir(), {"--color=never", "--oneline", "--first-parent", "side..main", "--", "m.obj"});
  CHECK(split_lines(first_range.out).size() == 1);
  CHECK(contains(first_range.out, "Merge side (merge; oldest version in the range"));
  CHECK(hash_tree(repo.dir()) == before);
}

TEST_CASE("log: -C and GIT_DIR find the repository like git does", "[cli]") {
  GitRepo repo;
  repo.write("m.obj", table_obj());
  repo.commit("Table");
  TempDir elsewhere;
  ProcessResult c = git_meshlog(elsewhere.dir(), {"--oneline", "-C", repo.dir(), "m.obj"});
  INFO(c.err);
  CHECK(c.exit_code == 0);
  CHECK(contains(c.out, "Table"));
  std::string bin_dir = std::filesystem::path(MESHLOG_BINARY).parent_path();
  ProcessResult env = run_process({MESHLOG_BINARY, "--oneline", "m.obj"}, elsewhere.dir(),
                                  {"GIT_DIR=" + repo.dir() + "/.git"});
  INFO(env.err);
  CHECK(env.exit_code == 0);
  CHECK(contains(env.out, "Table"));
}

TEST_CASE("log: a glTF reads its .bin from the same commit, not from the work tree", "[cli]") {
  GitRepo repo;
  // Two nodes draw one triangle mesh; the second commit moves node "right" from x 10 to 12,
  // which the root's scale of 2 makes a move of 4.
  std::string gltf = meshlog::test::instanced_gltf("buffers/tri.bin");
  repo.write("scene.gltf", gltf);
  repo.write("buffers/tri.bin", meshlog::test::triangle_buffer());
  repo.commit("Scene");
  std::string moved = gltf;
  const std::string from = "\"translation\": [10, 0, 0]";
  size_t at = moved.find(from);
  REQUIRE(at != std::string::npos);
  moved.replace(at, from.size(), "\"translation\": [12, 0, 0]");
  repo.write("scene.gltf", moved);
  repo.commit("Move the right one");
  std::filesystem::remove(repo.dir() + "/buffers/tri.bin");  // only the commits have it now
  ProcessResult r = git_meshlog(repo.dir(), {"--color=never", "scene.gltf"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.out, "\"right\" moved by (4, 0, 0)"));
  CHECK(!contains(r.out, "unreadable"));
}

TEST_CASE("log: two versions with the same .gltf blob and other buffers are read apart", "[cli]") {
  // The .gltf goes back to its first bytes in the third commit while its buffer has moved a
  // corner since the first: the first and the third version are not the same model.
  GitRepo repo;
  const std::string gltf = meshlog::test::instanced_gltf("tri.bin");
  repo.write("scene.gltf", gltf);
  repo.write("tri.bin", meshlog::test::triangle_buffer());
  repo.commit("Scene");
  std::string moved = gltf;
  const std::string from = "\"translation\": [10, 0, 0]";
  const size_t at = moved.find(from);
  REQUIRE(at != std::string::npos);
  moved.replace(at, from.size(), "\"translation\": [12, 0, 0]");
  repo.write("scene.gltf", moved);
  repo.commit("Move the right one");
  std::string buffer = meshlog::test::triangle_buffer();
  const float x = 0.5f;
  std::memcpy(buffer.data() + 12, &x, 4);  // the second corner from x 1 to 0.5
  repo.write("scene.gltf", gltf);
  repo.write("tri.bin", buffer);
  repo.commit("Back, with a corner moved");
  ProcessResult r = git_meshlog(repo.dir(), {"--color=never", "--format=json", "scene.gltf"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(!contains(r.out, "\"restores\""));
  CHECK(contains(r.out, "\"op\": \"size_decreased\""));
}

TEST_CASE("log: a part missing from one version and back in the next is named both times",
          "[cli]") {
  GitRepo repo;
  repo.write("model.obj", table_obj({.lamp = true}));
  repo.commit("Table with a lamp");
  repo.write("model.obj", table_obj());
  repo.commit("Lamp taken off");
  repo.write("model.obj", table_obj({.lamp = true}));
  repo.commit("Lamp back");
  ProcessResult r = git_meshlog(repo.dir(), {"--color=never", "model.obj"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  // The lamp keeps its flow across the gap (no deletion, no addition), and the log says where
  // it was missing and where it came back.
  const size_t back = r.out.find("Lamp back"), off = r.out.find("Lamp taken off");
  REQUIRE(back != std::string::npos);
  REQUIRE(off != std::string::npos);
  const std::string back_step = r.out.substr(back, off - back);
  const std::string off_step = r.out.substr(off, r.out.find("Table with a lamp") - off);
  CHECK(contains(off_step, "\"lamp\" not in this version (back in "));
  CHECK(contains(back_step, "\"lamp\" back, after 1 version without it (since "));
  CHECK(!contains(r.out, "deleted"));
  CHECK(!contains(r.out, "added"));
  CHECK(!contains(off_step, "no part changed"));

  ProcessResult oneline = git_meshlog(repo.dir(), {"--color=never", "--oneline", "model.obj"});
  CHECK(contains(oneline.out, "Lamp taken off (1 missing)"));
  CHECK(contains(oneline.out, "restores the version of"));
  CHECK(contains(oneline.out, "; 1 back)"));
}
