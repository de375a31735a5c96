// read_up_to: the bytes of an open file, into a buffer that is not zero-filled first: read()
// writes every byte kept, and a big model's zero fill (or a cache entry's, 40 MB for a
// 1.6M-triangle version) cost as much as reading it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "util/bytes.hpp"

namespace meshlog {

struct ReadUpTo {
  Bytes bytes;    // what was read: `size` bytes, fewer when the file ended first
  int error = 0;  // errno of a read that failed (bytes then hold what came before), 0 if none
};

// Reads up to `size` bytes from `fd` where it stands, retrying when interrupted.
ReadUpTo read_up_to(int fd, size_t size);

// Reads exactly `n` bytes at `offset` of `fd` into `to` (pread, retrying when interrupted); false
// when the file ends first or a read fails.
bool read_at(int fd, uint64_t offset, void* to, size_t n);

}  // namespace meshlog
