// bench-read_file: what getting a big model file's bytes costs before parsing, three ways —
// read() into fresh memory on 4 KB pages, read() into memory advised to take 2 MB pages (as
// git-meshlog's big blocks are, util/huge_pages), and mapping it (util/mapped_file, what
// read_disk_file does from 4 MB on) — each followed by one walk over the bytes, as a parser
// makes. Fresh memory is cleared by the kernel before use; a mapping of a file in the page cache
// is not. Best and median of 7 runs each, ms.
//
//   bench-read_file [file]   (default: a 76 MB OBJ-like text written to a temporary file)
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "util/huge_pages.hpp"
#include "util/mapped_file.hpp"
#include "util/read_up_to.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// One byte of every cache line, so the walk touches every page.
unsigned walk(const char* p, size_t n) {
  unsigned sum = 0;
  for (size_t i = 0; i < n; i += 64) sum += static_cast<unsigned char>(p[i]);
  return sum;
}

void report(const char* what, std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  std::printf("%-44s best %7.1f   median %7.1f\n", what, ms.front(), ms[ms.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  std::string path;
  bool temporary = false;
  if (argc > 1) {
    path = argv[1];
  } else {
    const char* dir = std::getenv("TMPDIR");
    path = std::string(dir ? dir : "/tmp") + "/bench-read_file.obj";
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; out.tellp() < (std::streamoff{76} << 20); ++i)
      out << "v " << i * 0.001 << " 1.875 0.03750000149011612\nf 1 3 2\n";
    temporary = true;
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  struct stat st;
  if (fd < 0 || ::fstat(fd, &st) != 0 || st.st_size == 0) {
    std::fprintf(stderr, "bench-read_file: cannot read %s\n", path.c_str());
    return 1;
  }
  const size_t n = size_t(st.st_size);
  {  // into the page cache first, as a file just written or read before is
    std::vector<char> warm(1 << 20);
    for (size_t at = 0; at < n; at += warm.size())
      if (::pread(fd, warm.data(), warm.size(), off_t(at)) < 0) break;
  }
  std::printf("%s: %.1f MB\n", path.c_str(), n / 1e6);
  unsigned sink = 0;
  auto time = [&](const std::function<void()>& run) {
    std::vector<double> ms;
    for (int k = 0; k < 7; ++k) {
      const auto t0 = Clock::now();
      run();
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    return ms;
  };
  report("read() into 4 KB pages, then a walk", time([&] {
           char* p = static_cast<char*>(std::malloc(n));
           if (p && meshlog::read_at(fd, 0, p, n)) sink += walk(p, n);
           std::free(p);
         }));
  report("read() into 2 MB pages, then a walk", time([&] {
           char* p = static_cast<char*>(meshlog::allocate_advised(n));
           if (p && meshlog::read_at(fd, 0, p, n)) sink += walk(p, n);
           std::free(p);
         }));
  report("mapped (map_file), then a walk", time([&] {
           if (std::optional<meshlog::Bytes> b = meshlog::map_file(fd, n))
             sink += walk(b->view().data(), n);
         }));
  ::close(fd);
  if (temporary) ::unlink(path.c_str());
  return sink == 42 ? 2 : 0;  // keeps the walks
}
