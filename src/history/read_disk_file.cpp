#include "history/read_disk_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>

#include "util/errors.hpp"
#include "util/mapped_file.hpp"
#include "util/read_up_to.hpp"

namespace meshlog {
namespace {

// From this size on a file is mapped rather than read (util/mapped_file): below it, clearing the
// fresh pages costs less than the mapping's system calls and faults.
constexpr uint64_t kMapBytes = uint64_t{4} << 20;

const char* kind_of(mode_t mode) {
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

struct Fd {
  int fd;
  explicit Fd(int fd) : fd(fd) {}
  Fd(Fd&& other) noexcept : fd(other.fd) { other.fd = -1; }
  ~Fd() {
    if (fd >= 0) close(fd);
  }
};

// Opens `path` and checks it is a regular file; `size` is set from the opened file.
Fd open_regular_file(const std::string& path, uint64_t& size) {
  Fd file{open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  struct stat st;
  int err = file.fd < 0 || fstat(file.fd, &st) != 0 ? errno : 0;
  if (err == ENOENT || err == ENOTDIR)
    throw fatal(fmt::format("cannot read '{}': No such file or directory", path));
  if (err) throw fatal(fmt::format("cannot read '{}': {}", path, std::strerror(err)));
  if (S_ISDIR(st.st_mode)) throw fatal(fmt::format("'{}' is a directory", path));
  if (!S_ISREG(st.st_mode))
    throw fatal(
        fmt::format("cannot read '{}': not a regular file ({})", path, kind_of(st.st_mode)));
  size = uint64_t(st.st_size);
  return file;
}

}  // namespace

uint64_t require_regular_file(const std::string& path) {
  uint64_t size = 0;
  open_regular_file(path, size);
  return size;
}

FrameBytes read_disk_file(const std::string& path, const ReadLimits& limits) {
  uint64_t size = 0;
  Fd file = open_regular_file(path, size);
  if (std::string why = size_limit_error(size, limits); !why.empty())
    return FrameStatus{FrameStatus::Kind::unreadable, why};
  if (size >= kMapBytes)
    if (std::optional<Bytes> mapped = map_file(file.fd, size_t(size))) return std::move(*mapped);
  ReadUpTo got = read_up_to(file.fd, size);
  if (got.error) throw fatal(fmt::format("cannot read '{}': {}", path, std::strerror(got.error)));
  return std::move(got.bytes);
}

SiblingReader disk_siblings(const std::string& model_path, const ReadLimits& limits) {
  std::error_code ec;
  std::filesystem::path folder =
      std::filesystem::weakly_canonical(std::filesystem::absolute(model_path, ec), ec)
          .parent_path();
  if (ec) return {};
  return [folder, limits](std::string_view relative) -> std::optional<std::string> {
    std::error_code ec;
    std::filesystem::path file = std::filesystem::weakly_canonical(folder / relative, ec);
    if (ec) return std::nullopt;
    // Inside means the folder's components are a prefix of the file's.
    auto [f, p] = std::mismatch(folder.begin(), folder.end(), file.begin(), file.end());
    if (f != folder.end() || p == file.end()) return std::nullopt;
    try {
      FrameBytes read = read_disk_file(file.string(), limits);
      if (!read.status.ok()) return std::nullopt;
      std::string bytes(read.bytes.view());
      if (read.bytes.damaged()) return std::nullopt;  // it shrank while it was copied
      return bytes;
    } catch (const FatalError&) {
      return std::nullopt;
    }
  };
}

}  // namespace meshlog
