// mapped_file: the bytes of a big regular file mapped read-only instead of read into a fresh
// buffer. read() fills new memory the kernel must clear first; a read-only mapping uses the page
// cache's own pages. bench-read_file, the 80 MB OBJ fixture read and walked once: 55–60 ms into
// 4 KB pages, 18–22 ms into 2 MB pages (and up to 250 ms when the kernel is slow to clear
// them), 12–13 ms mapped.
//
// A mapped file that shrinks while it is mapped makes every read of its lost pages raise SIGBUS.
// A guard catches that for the mappings made here: it maps zeros over the lost pages, so the
// reader goes on over zeros, and marks the mapping damaged; the caller then reports the version
// as changed while it was read (damage_error) instead of the process dying. A SIGBUS anywhere
// else goes to the handler that was installed before (or the default one).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "util/bytes.hpp"

namespace meshlog {

// The first `size` (> 0) bytes of the open file `fd`, mapped and guarded. Nothing when the file
// cannot be mapped or too many mappings are alive at once; the caller reads it instead.
std::optional<Bytes> map_file(int fd, size_t size);

// The message for bytes whose file shrank while they were read (Bytes::damaged), else "".
std::string damage_error(const Bytes& bytes);

}  // namespace meshlog
