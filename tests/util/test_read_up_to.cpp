#include <fcntl.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <string>

#include "util/read_up_to.hpp"

namespace meshlog {
namespace {

// A pipe holding `text`, its write end closed: reads end where the text ends.
int pipe_with(const std::string& text) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  REQUIRE(::write(fds[1], text.data(), text.size()) == ssize_t(text.size()));
  ::close(fds[1]);
  return fds[0];
}

TEST_CASE("read_up_to: the bytes asked for, all of them", "[util]") {
  const int fd = pipe_with("v 0 0 0\nv 1 0 0\n");
  ReadUpTo got = read_up_to(fd, 8);
  CHECK(got.error == 0);
  CHECK(got.bytes == "v 0 0 0\n");
  CHECK(read_up_to(fd, 100).bytes == "v 1 0 0\n");  // fewer when the file ends first
  CHECK(read_up_to(fd, 100).bytes.empty());
  ::close(fd);
}

TEST_CASE("read_up_to: a failed read says why", "[util]") {
  const int fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);  // open, but not for reading
  REQUIRE(fd >= 0);
  ReadUpTo got = read_up_to(fd, 16);
  CHECK(got.error == EBADF);
  CHECK(got.bytes.empty());
  ::close(fd);
}

}  // namespace
}  // namespace meshlog
