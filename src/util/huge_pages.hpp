// huge_pages: big blocks of memory on Linux's 2 MB pages. On the virtual machines git-meshlog is
// measured on, a page fault and a TLB miss cost so much that filling a fresh 76 MB buffer with
// 4 KB pages took longer than parsing it (read() of a 76 MB file: 245 ms, 15 ms on 2 MB pages;
// walking it once afterwards: 110 ms, 6 ms). The kernel here hands out 2 MB pages only where they
// are asked for (transparent_hugepage=madvise), so the whole 2 MB pages inside every block with
// a mapping of its own (kOwnMappingBytes, 4 MB, and more) are advised: this program's own
// (operator new is replaced in huge_pages.cpp) and libgit2's (git/libgit2_allocator.hpp).
// Smaller blocks lie in glibc's heaps, where advised pages would outlive the block under the
// small blocks that take its place, each 2 MB page resident whole.
#pragma once

#include <cstddef>

// The sanitizers bring their own operator new, which checks that new goes with delete: it is kept
// there, and only libgit2's blocks and allocate_advised's are advised.
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define MESHLOG_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MESHLOG_SANITIZED 1
#endif
#if !defined(MESHLOG_SANITIZED)
#define MESHLOG_SANITIZED 0
#endif

namespace meshlog {

// Whether operator new is this file's (every big C++ block advised).
inline constexpr bool kNewAdvisesHugePages = !MESHLOG_SANITIZED;

// Advises the whole 2 MB pages inside [p, p + bytes) to be backed by 2 MB pages. Only a hint:
// where it is refused or unsupported nothing changes.
void advise_huge_pages(void* p, size_t bytes);

// malloc(bytes), advised as above from kOwnMappingBytes on; nullptr when out of memory, as malloc.
// Freed with free().
void* allocate_advised(size_t bytes);
void* reallocate_advised(void* p, size_t bytes);

}  // namespace meshlog
