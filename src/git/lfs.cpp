#include "git/lfs.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "util/sha256.hpp"

namespace meshlog {

namespace {

namespace fs = std::filesystem;

constexpr std::string_view kPointerVersion = "version https://git-lfs.github.com/spec/v1";
constexpr size_t kMaxPointerBytes = 1024;

std::optional<std::string> config_value(const Repository& repo, const std::string& key) {
  git_config* raw = nullptr;
  if (git_repository_config_snapshot(&raw, repo.get()) < 0) return std::nullopt;
  ConfigHandle config(raw);
  git_buf buf = GIT_BUF_INIT;
  if (git_config_get_string_buf(&buf, config.get(), key.c_str()) < 0) return std::nullopt;
  std::string value(buf.ptr, buf.size);
  git_buf_dispose(&buf);
  return value;
}

bool file_has_size(const std::string& path, uint64_t size) {
  std::error_code ec;
  return fs::is_regular_file(path, ec) && fs::file_size(path, ec) == size && !ec;
}

}  // namespace

std::optional<LfsPointer> parse_lfs_pointer(std::string_view bytes) {
  if (bytes.size() >= kMaxPointerBytes || !bytes.starts_with(kPointerVersion)) return std::nullopt;
  std::string_view rest = bytes.substr(kPointerVersion.size());
  if (!rest.starts_with("\n") && !rest.starts_with("\r\n")) return std::nullopt;
  LfsPointer pointer;
  bool has_oid = false, has_size = false;
  while (!rest.empty()) {
    size_t end = rest.find('\n');
    std::string_view line = rest.substr(0, end);
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
    if (line.ends_with('\r')) line.remove_suffix(1);
    if (line.empty()) continue;
    if (line.starts_with("oid sha256:")) {
      std::string_view hex = line.substr(11);
      if (hex.size() != 64 || hex.find_first_not_of("0123456789abcdef") != std::string_view::npos)
        return std::nullopt;
      pointer.oid = hex;
      has_oid = true;
    } else if (line.starts_with("size ")) {
      std::string_view digits = line.substr(5);
      auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), pointer.size);
      if (ec != std::errc() || p != digits.data() + digits.size()) return std::nullopt;
      has_size = true;
    } else if (line.starts_with("ext-")) {
      pointer.extensions = true;
    }
  }
  if (!has_oid || !has_size) return std::nullopt;
  return pointer;
}

LfsStore lfs_store(const Repository& repo) {
  LfsStore store;
  fs::path common = git_repository_commondir(repo.get());
  fs::path storage = config_value(repo, "lfs.storage").value_or("lfs");
  if (storage.empty()) storage = "lfs";
  store.object_dirs.push_back(((storage.is_absolute() ? storage : common / storage) / "objects")
                                  .lexically_normal()
                                  .string());
  // git-lfs takes the first alternate only and looks for <its parent>/lfs/objects.
  std::ifstream alternates(common / "objects" / "info" / "alternates");
  std::string line;
  if (std::getline(alternates, line) && !line.empty()) {
    fs::path alternate = line;
    if (alternate.is_relative()) alternate = common / "objects" / alternate;
    store.object_dirs.push_back(
        (alternate.lexically_normal().parent_path() / "lfs" / "objects").string());
  }
  return store;
}

std::string lfs_object_path(const std::string& objects_dir, const std::string& oid) {
  return objects_dir + "/" + oid.substr(0, 2) + "/" + oid.substr(2, 2) + "/" + oid;
}

bool lfs_object_present(const LfsStore& store, const LfsPointer& pointer) {
  for (const std::string& dir : store.object_dirs)
    if (file_has_size(lfs_object_path(dir, pointer.oid), pointer.size)) return true;
  return false;
}

LfsObject read_lfs_object(const LfsStore& store, const LfsPointer& pointer, uint64_t max_bytes) {
  LfsObject result;
  if (pointer.extensions) {
    result.problem = "the pointer names LFS extensions, which only `git lfs smudge` undoes";
    return result;
  }
  for (const std::string& dir : store.object_dirs) {
    std::string path = lfs_object_path(dir, pointer.oid);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) continue;
    uint64_t size = fs::file_size(path, ec);
    // A copy of another size is a partial download; git-lfs would fetch it again.
    if (ec || size != pointer.size) {
      if (result.problem.empty())
        result.problem = fmt::format(
            "the local LFS store's copy has {} bytes, the pointer says {} (a partial download?)",
            size, pointer.size);
      continue;
    }
    if (size > max_bytes) {
      result.problem =
          fmt::format("the object has {} bytes, over the {} byte limit", size, max_bytes);
      return result;
    }
    std::ifstream in(path, std::ios::binary);
    std::string bytes(size, '\0');
    if (!in.read(bytes.data(), std::streamsize(size))) {
      if (result.problem.empty()) result.problem = "the local LFS store's copy cannot be read";
      continue;
    }
    if (sha256_hex(bytes) != pointer.oid) {
      if (result.problem.empty())
        result.problem =
            "the local LFS store's copy is damaged (its SHA-256 is not the pointer's; "
            "`git lfs fsck` moves it aside)";
      continue;
    }
    result.bytes = std::move(bytes);
    result.problem.clear();
    return result;
  }
  if (result.problem.empty()) result.problem = "its object is not in the local LFS store";
  return result;
}

}  // namespace meshlog
