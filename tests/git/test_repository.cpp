#include "git/repository.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <functional>

#include "support/git_repo.hpp"

namespace meshlog {
namespace {

using test::GitRepo;
using test::TempDir;

std::string fatal_message(const std::function<void()>& action) {
  try {
    action();
  } catch (const FatalError& e) {
    CHECK(e.exit_code == 128);
    return e.what();
  }
  return "no error";
}

TEST_CASE("open_repository: discovers the repository from a subdirectory", "[git]") {
  GitRepo repo;
  repo.write("models/chair/model.obj", "v 0 0 0\n");
  repo.commit("add");
  Repository opened = open_repository(repo.dir() + "/models/chair", GitEnvironment{});
  CHECK(opened.workdir == repo.dir() + "/");
  CHECK(opened.git_dir == repo.dir() + "/.git/");
}

TEST_CASE("open_repository: outside any repository fails like git", "[git]") {
  TempDir dir;
  GitEnvironment env;
  env.ceiling_directories = dir.dir();  // so a repository above the temp dir is not found
  CHECK(fatal_message([&] { open_repository(dir.dir(), env); }) ==
        "fatal: not a git repository (or any of the parent directories): .git");
  CHECK(fatal_message([&] { open_repository(dir.dir() + "/missing", env); }) ==
        "fatal: cannot change to '" + dir.dir() + "/missing': No such file or directory");
  GitEnvironment explicit_dir;
  explicit_dir.git_dir = dir.dir();
  CHECK(fatal_message([&] { open_repository(dir.dir(), explicit_dir); }) ==
        "fatal: not a git repository: '" + dir.dir() + "'");
}

TEST_CASE("open_repository: another user's repository is refused as git refuses it", "[git]") {
  if (::geteuid() != 0) {
    WARN("skipped: needs root to give the repository to another user");
    return;
  }
  GitRepo repo;
  repo.write("models/model.obj", "v 0 0 0\n");
  repo.commit("add");
  const std::string top = repo.dir();
  // The work tree's top and its .git belong to someone else (as after copying a checkout from
  // another machine's user), and no safe.directory names them. git's own message, with its
  // hint indented by spaces: a tab would be printed escaped.
  REQUIRE(::chown(top.c_str(), 4242, 4242) == 0);
  REQUIRE(::chown((top + "/.git").c_str(), 4242, 4242) == 0);
  const std::string expected = "fatal: detected dubious ownership in repository at '" + top +
                               "'\nTo add an exception for this directory, call:\n\n"
                               "        git config --global --add safe.directory " + top;
  GitEnvironment env;
  CHECK(fatal_message([&] { open_repository(top + "/models", env); }) == expected);
  env.git_dir = top + "/.git";
  CHECK(fatal_message([&] { open_repository(top, env); })
            .starts_with("fatal: detected dubious ownership in repository at '" + top + "/.git'"));
  REQUIRE(::chown((top + "/.git").c_str(), 0, 0) == 0);
  REQUIRE(::chown(top.c_str(), 0, 0) == 0);
  // Back to its owner: opened as before.
  CHECK(open_repository(top + "/models", GitEnvironment{}).workdir == top + "/");
}

TEST_CASE("open_repository: GIT_DIR and GIT_WORK_TREE are honoured", "[git]") {
  GitRepo repo;
  repo.write("models/model.obj", "v 0 0 0\n");
  repo.commit("add");
  TempDir elsewhere;

  GitEnvironment env;
  env.git_dir = repo.dir() + "/.git";
  env.work_tree = repo.dir();
  Repository opened = open_repository(elsewhere.dir(), env);
  CHECK(opened.git_dir == repo.dir() + "/.git/");
  CHECK(opened.workdir == repo.dir() + "/");

  // Relative GIT_DIR is relative to the start directory (-C), like git after chdir; with no
  // work tree configured the start directory is the top of the work tree (git's rule).
  GitEnvironment relative;
  relative.git_dir = "../.git";
  Repository from_models = open_repository(repo.dir() + "/models", relative);
  CHECK(from_models.git_dir == repo.dir() + "/.git/");
  CHECK(from_models.workdir == repo.dir() + "/models/");
}

TEST_CASE("repository_path: paths typed in a subdirectory become tree paths", "[git]") {
  GitRepo repo;
  repo.write("models/chair/model.obj", "v 0 0 0\n");
  repo.commit("add");
  std::string sub = repo.dir() + "/models";
  Repository opened = open_repository(sub, GitEnvironment{});
  CHECK(repository_path(opened, sub, "chair/model.obj") == "models/chair/model.obj");
  CHECK(repository_path(opened, sub, "./chair//model.obj") == "models/chair/model.obj");
  CHECK(repository_path(opened, sub + "/chair", "../chair/model.obj") == "models/chair/model.obj");
  CHECK(repository_path(opened, sub, "../top.obj") == "top.obj");  // need not exist
  CHECK(repository_path(opened, sub, ":/models/chair/model.obj") == "models/chair/model.obj");
  CHECK(repository_path(opened, "/", repo.dir() + "/models/x.obj") == "models/x.obj");
  CHECK(fatal_message([&] { repository_path(opened, sub, "../../x.obj"); }) ==
        "fatal: ../../x.obj: '../../x.obj' is outside repository at '" + repo.dir() + "/'");
  CHECK(fatal_message([&] {
          repository_path(opened, sub, ":/../x.obj");
        }).find("is outside repository") != std::string::npos);
}

TEST_CASE("repository_path: a symlinked start directory resolves into the repository", "[git]") {
  GitRepo repo;
  repo.write("models/model.obj", "v 0 0 0\n");
  repo.commit("add");
  TempDir links;
  std::filesystem::create_directory_symlink(repo.dir() + "/models", links.dir() + "/m");
  Repository opened = open_repository(links.dir() + "/m", GitEnvironment{});
  CHECK(repository_path(opened, links.dir() + "/m", "model.obj") == "models/model.obj");
}

}  // namespace
}  // namespace meshlog
