// keep_freed_memory: glibc's allocator told to reuse freed blocks of up to a few megabytes
// instead of returning them to the kernel. Every version of a model is read into buffers of a
// few hundred kilobytes (a blob, its parsed triangles, a part's samples and trees), each freed
// before the next is made; by default glibc maps each of those afresh and unmaps it on free, so
// every version pays its page faults again. Measured with `bench/history` on the shared
// histories: 6-13% less CPU (issue 7). Blocks of 4 MB and more (a big model's own buffers) are
// still mapped and unmapped on their own, so the peak memory of a big model does not grow.
#pragma once

#include <cstddef>

namespace meshlog {

// From this size on a block is a mapping of its own, unmapped when it is freed.
inline constexpr size_t kOwnMappingBytes = size_t{4} << 20;

// Call once, first thing in main(). Does nothing where the C library is not glibc.
void keep_freed_memory();

}  // namespace meshlog
