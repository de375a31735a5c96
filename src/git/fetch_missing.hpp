// fetch_missing: the objects a partial clone left on its promisor remote, fetched the way git's
// own lazy fetch does (promisor-remote.c), in one batch for the whole walk. libgit2 does not
// fetch on demand, so without this a blob-less clone (`git clone --filter=blob:none`) could not
// be read at all.
#pragma once

#include <string>
#include <vector>

#include "git/repository.hpp"

namespace meshlog {

// The ids (40 hex digits each) whose objects the repository's object database does not have.
std::vector<std::string> missing_objects(const Repository& repo,
                                         const std::vector<std::string>& ids);

// The promisor remotes in the order git asks them: every remote with remote.<name>.promisor
// true, then the one extensions.partialClone names. Empty for a repository that is not a
// partial clone.
std::vector<std::string> promisor_remotes(const Repository& repo);

struct FetchMissingOptions {
  std::string git = "git";       // the git program, looked up in PATH (tests pass a fake one)
  int timeout_ms = 3600 * 1000;  // one call may download a lot; past this the child is killed
};

// Fetches `ids` from the promisor remotes, each remote asked for what the previous ones did not
// give, with git's own command:
//   git --git-dir=<dir> -c fetch.negotiationAlgorithm=noop fetch <remote> --no-tags
//       --no-write-fetch-head --recurse-submodules=no --filter=blob:none --stdin
// with the ids on its stdin. It writes only into the object store (a new pack), as `git log -p`
// does in a partial clone. GIT_NO_LAZY_FETCH=1 turns it off, as in git. Returns the ids that
// are still missing afterwards.
std::vector<std::string> fetch_missing_objects(const Repository& repo,
                                               const std::vector<std::string>& ids,
                                               const FetchMissingOptions& options = {});

}  // namespace meshlog
