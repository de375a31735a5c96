#include "git/read_tree_file.hpp"

#include <catch2/catch.hpp>

#include "git/read_blob.hpp"
#include "git/walk_history.hpp"
#include "support/git_repo.hpp"

namespace meshlog {
namespace {

using test::GitRepo;

TEST_CASE("normalize_tree_path: resolves dots and refuses escapes", "[git]") {
  CHECK(normalize_tree_path("a/b/../c.mtl") == "a/c.mtl");
  CHECK(normalize_tree_path("./a//b/./c") == "a/b/c");
  CHECK(normalize_tree_path("tex\\wood.png") == "tex/wood.png");
  CHECK(normalize_tree_path("a/..") == "");
  CHECK(normalize_tree_path("a/../..") == std::nullopt);
  CHECK(normalize_tree_path("../x") == std::nullopt);
  CHECK(normalize_tree_path("/etc/passwd") == std::nullopt);
  CHECK(normalize_tree_path("\\etc") == std::nullopt);
  CHECK(normalize_tree_path("C:/x") == std::nullopt);
}

TEST_CASE("read_tree_file: reads siblings in the version's own commit", "[git]") {
  GitRepo repo;
  repo.write("m/chair.obj", "mtllib chair.mtl\n");
  repo.write("m/chair.mtl", "newmtl old\n");
  repo.write("secret.txt", "outside the model folder but inside the tree\n");
  std::string first = repo.commit("add");
  repo.write("m/chair.mtl", "newmtl new\n");
  std::string second = repo.commit("new material");
  repo.git("checkout -q -b tmp && ln -s ../secret.txt " +
           test::shell_quote(repo.dir() + "/m/link.mtl") + " && git -C " +
           test::shell_quote(repo.dir()) + " add m/link.mtl");
  std::string third = repo.commit("symlink");
  Repository opened = open_repository(repo.dir(), GitEnvironment{});

  CHECK(read_tree_file(opened, first, "m/chair.mtl") == "newmtl old\n");
  CHECK(read_tree_file(opened, second, "m/chair.mtl") == "newmtl new\n");
  CHECK(read_tree_file(opened, second, "m/../secret.txt").has_value());
  CHECK(read_tree_file(opened, second, "m/missing.mtl") == std::nullopt);
  CHECK(read_tree_file(opened, second, "m") == std::nullopt);  // a directory
  CHECK(read_tree_file(opened, second, "../etc/passwd") == std::nullopt);
  CHECK(read_tree_file(opened, second, "/etc/passwd") == std::nullopt);
  CHECK(read_tree_file(opened, third, "m/link.mtl") == std::nullopt);  // symlinks not followed
  CHECK_THROWS_AS(read_tree_file(opened, "1234", "m/chair.mtl"), FatalError);
}

TEST_CASE("read_blob: returns exact bytes including zeros", "[git]") {
  GitRepo repo;
  std::string binary("solid\0\x01\xff\r\n", 11);  // a binary STL-like payload with NUL bytes
  repo.write("b.stl", binary);
  repo.commit("binary");
  Repository opened = open_repository(repo.dir(), GitEnvironment{});
  WalkOptions options;
  options.path = "b.stl";
  std::vector<Version> versions = walk_history(opened, options);
  REQUIRE(versions.size() == 1);
  CHECK(read_blob(opened, versions[0].blob_id) == binary);
  CHECK_THROWS_AS(read_blob(opened, "not-hex"), FatalError);
  CHECK_THROWS_AS(read_blob(opened, std::string(40, '0')), FatalError);
}

}  // namespace
}  // namespace meshlog
