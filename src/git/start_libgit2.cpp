#include "git/start_libgit2.hpp"

#include <git2.h>

#include "git/libgit2.hpp"
#include "git/libgit2_allocator.hpp"

// libgit2's start-up goes without setting up TLS and SSH, which git-meshlog never uses:
// git/libgit2_stand_ins.

namespace meshlog {

void start_libgit2() {
  check(git_libgit2_init(), "initialising libgit2");
  // The first init has set the default allocator, and libgit2 1.5 allocates nothing before it.
  static const int allocator_set = git_libgit2_opts(GIT_OPT_SET_ALLOCATOR, libgit2_allocator());
  (void)allocator_set;
  // Objects are read as git cat-file reads them, without hashing each again: every version of
  // the model is read, and re-hashing them cost as much as parsing them (a corrupt blob still
  // fails to parse, as a frame with its error).
  git_libgit2_opts(GIT_OPT_ENABLE_STRICT_HASH_VERIFICATION, 0);
}

}  // namespace meshlog
