#include "git/libgit2_allocator.hpp"

#include <cstdlib>
#include <cstring>

#include "util/huge_pages.hpp"
#include "util/keep_freed_memory.hpp"

namespace meshlog {

namespace {

void* git_malloc(size_t n, const char*, int) {
  return allocate_advised(n);
}

// An object's inflated bytes are allocated here: calloc leaves a fresh mapping untouched, so the
// advice still applies to all of it. A product that does not fit is refused here, as libgit2
// expects (nullptr), not left to calloc (which a sanitizer's calloc reports instead).
void* git_calloc(size_t count, size_t size, const char*, int) {
  size_t bytes = 0;
  if (__builtin_mul_overflow(count, size, &bytes)) return nullptr;
  void* p = std::calloc(count, size);
  if (p && bytes >= kOwnMappingBytes) advise_huge_pages(p, bytes);
  return p;
}

char* git_strdup(const char* s, const char*, int) {
  return strdup(s);
}

// At most n bytes of s, and a NUL.
char* git_strndup(const char* s, size_t n, const char*, int) {
  return strndup(s, n);
}

// Exactly n bytes of s (which has them), and a NUL.
char* git_substrdup(const char* s, size_t n, const char*, int) {
  if (n == SIZE_MAX) return nullptr;
  char* out = static_cast<char*>(std::malloc(n + 1));
  if (!out) return nullptr;
  std::memcpy(out, s, n);
  out[n] = '\0';
  return out;
}

void* git_realloc(void* p, size_t n, const char*, int) {
  return reallocate_advised(p, n);
}

void* git_reallocarray(void* p, size_t count, size_t size, const char*, int) {
  size_t bytes = 0;
  if (__builtin_mul_overflow(count, size, &bytes)) return nullptr;
  return reallocate_advised(p, bytes);
}

void* git_mallocarray(size_t count, size_t size, const char* file, int line) {
  return git_reallocarray(nullptr, count, size, file, line);
}

void git_free(void* p) {
  std::free(p);
}

}  // namespace

git_allocator* libgit2_allocator() {
  static git_allocator allocator{git_malloc,       git_calloc,      git_strdup,
                                 git_strndup,      git_substrdup,   git_realloc,
                                 git_reallocarray, git_mallocarray, git_free};
  return &allocator;
}

}  // namespace meshlog
