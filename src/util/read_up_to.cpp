#include "util/read_up_to.hpp"

#include <unistd.h>

#include <cerrno>
#include <memory>

namespace meshlog {

ReadUpTo read_up_to(int fd, size_t size) {
  std::shared_ptr<char[]> buffer = std::make_shared_for_overwrite<char[]>(size);
  ReadUpTo out;
  size_t got = 0;
  while (got < size) {
    const ssize_t n = ::read(fd, buffer.get() + got, size - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      out.error = errno;
      break;
    }
    if (n == 0) break;  // the file ended (or shrank while being read)
    got += size_t(n);
  }
  const std::string_view view(buffer.get(), got);
  out.bytes = Bytes(std::move(buffer), view);
  return out;
}

bool read_at(int fd, uint64_t offset, void* to, size_t n) {
  for (size_t done = 0; done < n;) {
    const ssize_t got = ::pread(fd, static_cast<char*>(to) + done, n - done, off_t(offset + done));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    done += size_t(got);
  }
  return true;
}

}  // namespace meshlog
