// bisect_good: the known-good revision of a `git bisect` in progress, for `git meshlog check`
// run by `git bisect run` without --against.
#pragma once

#include <string>

#include "git/repository.hpp"

namespace meshlog {

// The newest refs/bisect/good-* by commit time (git marks each good commit with its own ref;
// the newest is usually the closest to the bad one), as the full ref name. Empty when there is
// none (no bisect in progress, or only a bad commit marked so far).
std::string bisect_good(const Repository& repo);

}  // namespace meshlog
