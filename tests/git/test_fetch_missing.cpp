#include "git/fetch_missing.hpp"

#include <catch2/catch.hpp>

#include "git/repository.hpp"
#include "support/git_repo.hpp"

namespace meshlog {

TEST_CASE("promisor_remotes: remote.<name>.promisor true, partialClone's remote last", "[git]") {
  // The entries are matched by name in our code since LeakSanitizer found libgit2 1.5's glob
  // iterator leaking per entry it skips; these are the names a match must and must not take.
  test::GitRepo g;
  g.git("config remote.origin.promisor true");
  g.git("config remote.dotted.name.promisor yes");  // a remote name may hold dots
  g.git("config remote.off.promisor false");
  g.git("config remote.origin.promisorx true");  // another key
  g.git("config xremote.a.promisor true");       // another section
  g.git("config remote.main.url /nowhere");
  g.git("config extensions.partialClone origin");
  Repository repo = open_repository(g.dir(), {});
  CHECK(promisor_remotes(repo) == std::vector<std::string>{"dotted.name", "origin"});
}

TEST_CASE("promisor_remotes: none in an ordinary repository", "[git]") {
  test::GitRepo g;
  g.git("config remote.origin.url /nowhere");
  Repository repo = open_repository(g.dir(), {});
  CHECK(promisor_remotes(repo).empty());
}

}  // namespace meshlog
