#include <catch2/catch.hpp>

#include "git/read_file_at.hpp"
#include "support/git_repo.hpp"

using namespace meshlog;

TEST_CASE("read_file_at: a file's bytes at a revision, nothing for a missing path", "[git]") {
  test::GitRepo g;
  g.write("a/m.obj", "one\n");
  std::string first = g.commit("one");
  g.write("a/m.obj", "two\n");
  g.commit("two");
  Repository repo = open_repository(g.dir(), {});
  auto head = read_file_at(repo, "HEAD", "a/m.obj");
  REQUIRE(head);
  CHECK(head->bytes == "two\n");
  auto old = read_file_at(repo, "HEAD~1", "a/m.obj");
  REQUIRE(old);
  CHECK(old->bytes == "one\n");
  CHECK(old->commit_id == first);
  CHECK(old->blob_id.size() == 40);
  CHECK_FALSE(read_file_at(repo, "HEAD", "a/nope.obj"));
  CHECK_FALSE(read_file_at(repo, "HEAD", "a"));  // a directory is not a file
  CHECK_THROWS_AS(read_file_at(repo, "no-such-branch", "a/m.obj"), FatalError);
}
