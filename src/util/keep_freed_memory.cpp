#include "util/keep_freed_memory.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace meshlog {

void keep_freed_memory() {
#if defined(__GLIBC__)
  // Fixed thresholds also turn off glibc's own adjustment, which raises the mmap threshold only
  // after the first large block has been freed, and per process, not per thread arena.
  mallopt(M_MMAP_THRESHOLD, int(kOwnMappingBytes));
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
#endif
}

}  // namespace meshlog
