// start_libgit2: git_libgit2_init, and the settings of the process's libgit2 that git-meshlog
// runs with.
#pragma once

namespace meshlog {

// git_libgit2_init (counted: each call needs one git_libgit2_shutdown), then, once per process,
// libgit2_allocator and no re-hashing of the objects read. Throws GitError when libgit2 cannot
// start.
void start_libgit2();

}  // namespace meshlog
