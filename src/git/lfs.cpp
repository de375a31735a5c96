#include "git/lfs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "util/run_child.hpp"
#include "util/sha256.hpp"

namespace meshlog {

namespace {

namespace fs = std::filesystem;

constexpr std::string_view kPointerVersion = "version https://git-lfs.github.com/spec/v1";
constexpr size_t kMaxPointerBytes = 1024;
constexpr size_t kCommitsPerFetch = 100;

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

// The remote `git lfs fetch` uses when given none (git-lfs-config(1), remote.lfsdefault): the
// current branch's remote, then remote.lfsdefault, then the only remote, then "origin".
std::string default_remote(const Repository& repo) {
  git_reference* head = nullptr;
  if (git_repository_head(&head, repo.get()) == 0) {
    std::unique_ptr<git_reference, Git2Free<git_reference_free>> owned(head);
    if (git_reference_is_branch(head)) {
      std::string branch = git_reference_shorthand(head);
      if (auto remote = config_value(repo, "branch." + branch + ".remote")) return *remote;
    }
  }
  if (auto remote = config_value(repo, "remote.lfsdefault")) return *remote;
  git_strarray remotes{};
  std::string only;
  if (git_remote_list(&remotes, repo.get()) == 0) {
    if (remotes.count == 1) only = remotes.strings[0];
    git_strarray_dispose(&remotes);
  }
  return only.empty() ? "origin" : only;
}

// An --include pattern (gitignore syntax, ','-separated list) that matches `path` from the top
// of the tree: a leading '/' anchors it; characters that mean something in a pattern or the
// list, and spaces at either end (git-lfs trims them), match as '?' (any one character).
std::string include_pattern(const std::string& path) {
  std::string out = "/";
  for (size_t i = 0; i < path.size(); ++i) {
    char c = path[i];
    bool edge_space = c == ' ' && (i == 0 || i + 1 == path.size());
    out += std::strchr("*?[]\\,!#", c) != nullptr || edge_space ? '?' : c;
  }
  return out;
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

std::optional<LfsPointer> blob_lfs_pointer(const Repository& repo, const std::string& blob_id) {
  git_oid oid = parse_oid(blob_id, "reading blob");
  git_odb* raw_odb = nullptr;
  check(git_repository_odb(&raw_odb, repo.get()), "opening the object database");
  std::unique_ptr<git_odb, Git2Free<git_odb_free>> odb(raw_odb);
  size_t size = 0;
  git_object_t type = GIT_OBJECT_INVALID;
  check(git_odb_read_header(&size, &type, odb.get(), &oid), "reading blob");
  if (size >= kMaxPointerBytes) return std::nullopt;
  git_odb_object* raw_object = nullptr;
  check(git_odb_read(&raw_object, odb.get(), &oid), "reading blob");
  std::unique_ptr<git_odb_object, Git2Free<git_odb_object_free>> object(raw_object);
  return parse_lfs_pointer(std::string_view(
      static_cast<const char*>(git_odb_object_data(raw_object)), git_odb_object_size(raw_object)));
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

std::string lfs_fetch(const Repository& repo, const std::vector<LfsVersion>& versions,
                      const LfsFetchOptions& options) {
  std::map<std::string, std::vector<std::string>> commits_by_path;
  for (const LfsVersion& v : versions) {
    std::vector<std::string>& commits = commits_by_path[v.path];
    if (std::find(commits.begin(), commits.end(), v.commit) == commits.end())
      commits.push_back(v.commit);
  }
  std::string remote = default_remote(repo);
  std::vector<std::string> base = {options.git, "--git-dir=" + repo.git_dir};
  if (!repo.workdir.empty()) base.push_back("--work-tree=" + repo.workdir);
  for (const char* arg : {"-c", "lfs.fetchrecentalways=false", "lfs", "fetch"}) base.push_back(arg);
  for (const auto& [path, commits] : commits_by_path) {
    for (size_t from = 0; from < commits.size(); from += kCommitsPerFetch) {
      std::vector<std::string> argv = base;
      argv.push_back("--include=" + include_pattern(path));
      argv.push_back("--exclude=");
      argv.push_back(remote);
      size_t to = std::min(commits.size(), from + kCommitsPerFetch);
      argv.insert(argv.end(), commits.begin() + long(from), commits.begin() + long(to));
      int status = run_helper(argv, options.timeout_ms);
      if (status != 0)
        return status < 0 ? "`git lfs fetch` could not run or did not finish"
                          : fmt::format("`git lfs fetch` exited with {}", status);
    }
  }
  return "";
}

}  // namespace meshlog
