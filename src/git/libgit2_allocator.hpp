// libgit2_allocator: libgit2's memory from malloc, as its own allocator takes it, with the big
// blocks (a blob's inflated bytes, 76 MB for a big model) on 2 MB pages (util/huge_pages.hpp).
#pragma once

#include <git2.h>
#include <git2/sys/alloc.h>

namespace meshlog {

// The allocator for GIT_OPT_SET_ALLOCATOR. Everything it allocates is freed with free(), so
// blocks from libgit2's default allocator may be freed by it and the other way round.
git_allocator* libgit2_allocator();

}  // namespace meshlog
