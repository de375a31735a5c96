#include "util/huge_pages.hpp"

#include <cstdint>
#include <cstdlib>
#include <new>

#include "util/keep_freed_memory.hpp"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace meshlog {

namespace {

constexpr uintptr_t kHuge = uintptr_t{2} << 20;

}  // namespace

void advise_huge_pages(void* p, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (bytes < kHuge) return;
  const uintptr_t begin = reinterpret_cast<uintptr_t>(p);
  const uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t last = (begin + bytes) & ~(kHuge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

// Only blocks with a mapping of their own: advice given to a heap's pages would stay with them
// when the block is freed and small blocks take its place, each keeping 2 MB resident.
void* allocate_advised(size_t bytes) {
  void* p = std::malloc(bytes);
  if (p && bytes >= kOwnMappingBytes) advise_huge_pages(p, bytes);
  return p;
}

void* reallocate_advised(void* p, size_t bytes) {
  void* q = std::realloc(p, bytes);
  if (q && bytes >= kOwnMappingBytes) advise_huge_pages(q, bytes);
  return q;
}

}  // namespace meshlog

#if !MESHLOG_SANITIZED

namespace {

void* allocate_or_throw(std::size_t bytes) {
  for (;;) {
    if (void* p = meshlog::allocate_advised(bytes ? bytes : 1)) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

// Every C++ allocation goes through here, so a vector of a big model's triangles, a file's bytes
// or a weld's table is advised wherever it is made. Aligned and nothrow forms are libstdc++'s,
// which call these or malloc themselves; they free with free() as these do.
void* operator new(std::size_t bytes) {
  return allocate_or_throw(bytes);
}
void* operator new[](std::size_t bytes) {
  return allocate_or_throw(bytes);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

#endif
