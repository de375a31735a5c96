// reserve_pages: vector::reserve for the big output buffers of the native readers, asking Linux
// for transparent huge pages.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace meshlog {

// Reserves room for `count` elements in `v` (which is expected to be empty). For buffers of a few
// megabytes and more, the kernel is advised to back them with 2 MB pages: filling a fresh 100 MB
// buffer costs ~25,000 page faults with 4 KB pages, and on virtual machines those faults, not the
// parsing, dominated the load time (bench-loaders: ~350 ms against ~20 ms). The advice is only a
// hint; where it is refused or unsupported this is a plain reserve.
template <typename T>
void reserve_pages(std::vector<T>& v, size_t count) {
  v.reserve(count);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr uintptr_t kHuge = uintptr_t{2} << 20;
  size_t bytes = v.capacity() * sizeof(T);
  if (bytes < 2 * kHuge) return;
  uintptr_t begin = reinterpret_cast<uintptr_t>(v.data());
  uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  uintptr_t last = (begin + bytes) & ~(kHuge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#endif
}

}  // namespace meshlog
