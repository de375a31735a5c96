#include <fcntl.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <string>

#include "support/git_repo.hpp"
#include "support/meshlog_runner.hpp"
#include "util/mapped_file.hpp"

namespace meshlog {
namespace {

std::string pattern(size_t n) {
  std::string s(n, '\0');
  for (size_t i = 0; i < n; ++i) s[i] = char('a' + i % 26);
  return s;
}

TEST_CASE("map_file: the file's bytes, where the page cache has them", "[util]") {
  test::TempDir tmp;
  const std::string bytes = pattern(3 * 4096 + 17);
  const int fd = ::open(test::write_file(tmp, "m.obj", bytes).c_str(), O_RDONLY | O_CLOEXEC);
  REQUIRE(fd >= 0);
  std::optional<Bytes> mapped = map_file(fd, bytes.size());
  ::close(fd);  // the mapping keeps the file
  REQUIRE(mapped);
  CHECK(mapped->view() == bytes);
  CHECK(mapped->owner() != nullptr);
  CHECK_FALSE(mapped->damaged());
  CHECK(damage_error(*mapped).empty());
  Bytes moved = std::move(*mapped);
  CHECK(moved.view() == bytes);
  CHECK_FALSE(mapped->damaged());  // a moved-from Bytes has nothing, damaged or not
  CHECK_FALSE(map_file(fd, 0));
}

TEST_CASE("map_file: a file that shrinks while mapped reads as zeros past its end, damaged",
          "[util]") {
  test::TempDir tmp;
  const size_t page = size_t(::sysconf(_SC_PAGESIZE));
  const std::string bytes = pattern(8 * page);
  const std::string path = test::write_file(tmp, "m.obj", bytes);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  REQUIRE(fd >= 0);
  std::optional<Bytes> mapped = map_file(fd, bytes.size());
  ::close(fd);
  REQUIRE(mapped);
  CHECK(mapped->view()[page + 1] == bytes[page + 1]);
  REQUIRE(::truncate(path.c_str(), off_t(2 * page)) == 0);  // as an exporter rewriting it does
  const std::string_view view = mapped->view();
  CHECK(view.substr(0, 2 * page) == std::string_view(bytes).substr(0, 2 * page));
  CHECK(view[5 * page + 3] == '\0');  // SIGBUS without the guard
  CHECK(view.back() == '\0');
  CHECK(mapped->damaged());
  CHECK(damage_error(*mapped).find("changed while it was read") != std::string::npos);
}

TEST_CASE("map_file: a SIGBUS outside its mappings still ends the process", "[util]") {
  test::TempDir tmp;
  const size_t page = size_t(::sysconf(_SC_PAGESIZE));
  const std::string path = test::write_file(tmp, "m.obj", pattern(4 * page));
  {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    REQUIRE(fd >= 0);
    REQUIRE(map_file(fd, 4 * page));  // installs the guard
    ::close(fd);
  }
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {  // a mapping of its own, not map_file's
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    void* p = ::mmap(nullptr, 4 * page, PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED || ::truncate(path.c_str(), 0) != 0) ::_exit(2);
    const volatile char c = static_cast<const char*>(p)[3 * page];
    (void)c;
    ::_exit(0);  // survived: the guard swallowed a fault that was not its own
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  // Killed by SIGBUS, or a sanitizer's handler (the one before ours) reported it and exited.
  const bool bus = WIFSIGNALED(status) && WTERMSIG(status) == SIGBUS;
  const bool reported = WIFEXITED(status) && WEXITSTATUS(status) != 0 && WEXITSTATUS(status) != 2;
  CHECK((bus || reported));
}

}  // namespace
}  // namespace meshlog
