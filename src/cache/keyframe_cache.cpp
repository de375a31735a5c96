#include "cache/keyframe_cache.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <thread>
#include <vector>

#include "analysis/engine_id.hpp"
#include "util/mapped_file.hpp"
#include "util/read_up_to.hpp"
#include "util/sha256.hpp"

namespace meshlog {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kTemporaryPrefix = ".tmp-";
constexpr int64_t kStaleTemporarySeconds = 3600;

// The file opened for reading, when it is a regular file, and its size; -1 otherwise.
int open_regular(const std::string& path, uint64_t& size) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return -1;
  struct stat st;
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return -1;
  }
  size = uint64_t(st.st_size);
  return fd;
}

// The whole file, or nothing when it cannot be read.
std::optional<Bytes> read_file(const std::string& path) {
  uint64_t size;
  const int fd = open_regular(path, size);
  if (fd < 0) return std::nullopt;
  std::optional<Bytes> out;
  ReadUpTo got = read_up_to(fd, size_t(size));
  if (!got.error && got.bytes.size() == size) out = std::move(got.bytes);
  ::close(fd);
  return out;
}

// Writes the pieces one after another, many per system call.
bool write_all(int fd, std::vector<std::string_view> pieces) {
  size_t next = 0;
  while (next < pieces.size()) {
    if (pieces[next].empty()) {
      ++next;
      continue;
    }
    iovec io[IOV_MAX < 1024 ? IOV_MAX : 1024];
    int count = 0;
    for (size_t i = next; i < pieces.size() && count < int(std::size(io)); ++i)
      io[count++] = {const_cast<char*>(pieces[i].data()), pieces[i].size()};
    ssize_t n = ::writev(fd, io, count);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    for (; n > 0; ++next) {  // past what was written; a piece written in part is cut
      const size_t taken = std::min(size_t(n), pieces[next].size());
      pieces[next].remove_prefix(taken);
      n -= ssize_t(taken);
      if (!pieces[next].empty()) break;
    }
  }
  return true;
}

std::string extension_of(std::string_view file_name) {
  const size_t slash = file_name.find_last_of('/');
  const size_t dot = file_name.find_last_of('.');
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return {};
  std::string ext(file_name.substr(dot + 1));
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

KeyframeCache::KeyframeCache(std::string dir, uint64_t max_bytes, bool writable)
    : dir_(std::move(dir)), max_bytes_(max_bytes), writable_(writable) {
  if (!dir_.empty() && dir_.back() != '/') dir_ += '/';
}

KeyframeCache::~KeyframeCache() {
  if (stored_) trim();
}

std::string KeyframeCache::key(std::string_view blob_id, std::string_view file_name,
                               const ReadLimits& limits, const AnalysisOptions& options) {
  // Of the options, only epsilon reaches make_keyframe (hierarchy and groups); %a is exact.
  char epsilon[64];
  std::snprintf(epsilon, sizeof epsilon, "%a", options.epsilon);
  std::string key = "blob ";
  key += blob_id;
  key += "\nreader ";
  key += extension_of(file_name);
  key += "\nlimits " + std::to_string(limits.max_bytes) + " " +
         std::to_string(limits.max_triangles) + " " + std::to_string(limits.importer_memory) +
         " " + std::to_string(limits.importer_cpu_seconds) + " " +
         std::to_string(limits.importer_wall_seconds);
  key += "\nepsilon ";
  key += epsilon;
  key += "\nengine ";
  key += engine_id();
  key += '\n';
  return key;
}

bool KeyframeCache::ours(std::string_view key) {
  return key.find("\nengine " + std::string(engine_id()) + "\n") != std::string_view::npos;
}

std::string KeyframeCache::path_of(const std::string& key) const {
  const std::string h = sha256_hex(key);
  return dir_ + h.substr(0, 2) + "/" + h.substr(2);
}

std::optional<StoredKeyframe> KeyframeCache::find(const std::string& key, SurfacePool* pool) {
  // Only what the keyframe needs is read: the record's head and the surfaces the pool does not
  // have (an unchanged part is in many versions' records). When new surfaces are most of it, the
  // record is mapped and they are used where they lie in the page cache, with no copy and no
  // fresh memory to fault in. That is safe because the cache never changes a file in place: it
  // writes a new one and renames it over (write) or unlinks it, and a mapping keeps its file.
  const std::string path = path_of(key);
  uint64_t size;
  const int fd = open_regular(path, size);
  if (fd < 0) return std::nullopt;
  RecordReader source;
  source.size = size;
  source.read = [fd](uint64_t offset, void* to, size_t n) { return read_at(fd, offset, to, n); };
  // Mapped with the guard (util/mapped_file): a record someone truncates while it is mapped reads
  // as zeros past its new end instead of raising SIGBUS, and one damaged while it is decoded is
  // not used.
  std::optional<Bytes> whole;
  source.whole = [fd, size = size_t(size), &whole]() -> std::optional<Bytes> {
    whole = map_file(fd, size);
    return whole;
  };
  std::optional<StoredKeyframe> stored = decode_keyframe(source, key, pool);
  ::close(fd);
  if (stored && whole && whole->damaged()) stored.reset();
  if (stored)
    mark_used(path);
  else
    erase(key);  // corrupt or from a colliding key: it would never be read
  return stored;
}

void KeyframeCache::store(const std::string& key, const StoredKeyframe& stored) {
  if (!writable_) return;
  // In pieces: a big model's surfaces are written from where they lie, not copied first.
  const KeyframeRecord record = encode_keyframe_pieces(key, stored);
  write(key, record.pieces());
}

std::optional<Bytes> KeyframeCache::read(const std::string& key) {
  const std::string path = path_of(key);
  std::optional<Bytes> bytes = read_file(path);
  if (bytes) mark_used(path);
  return bytes;
}

void KeyframeCache::mark_used(const std::string& path) {
  if (writable_) ::utimensat(AT_FDCWD, path.c_str(), nullptr, 0);  // for the LRU trim
}

void KeyframeCache::erase(const std::string& key) {
  if (writable_) ::unlink(path_of(key).c_str());
}

void KeyframeCache::write(const std::string& key, std::string_view bytes) {
  write(key, std::vector<std::string_view>{bytes});
}

void KeyframeCache::write(const std::string& key, const std::vector<std::string_view>& pieces) {
  if (!writable_) return;
  uint64_t size = 0;
  for (std::string_view piece : pieces) size += piece.size();
  if (size > max_bytes_ / 4) return;  // one entry must not empty the cache
  const std::string path = path_of(key);
  const std::string folder = path.substr(0, path.rfind('/'));
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) {
    writable_ = false;  // read-only: say nothing, run without storing
    return;
  }
  const std::string temporary =
      folder + "/" + std::string(kTemporaryPrefix) + std::to_string(::getpid()) + "-" +
      std::to_string(counter_.fetch_add(1)) + "-" +
      std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    writable_ = false;
    return;
  }
  const bool written = write_all(fd, pieces);
  const bool closed = ::close(fd) == 0;
  if (!written || !closed || ::rename(temporary.c_str(), path.c_str()) != 0) {
    ::unlink(temporary.c_str());
    return;
  }
  stored_ = true;
}

void KeyframeCache::trim() {
  struct Entry {
    int64_t mtime;
    uint64_t bytes;
    std::string path;
  };
  std::vector<Entry> entries;
  uint64_t total = 0;
  const int64_t now = int64_t(std::time(nullptr));
  std::error_code ec;
  for (fs::directory_iterator folder(dir_, ec), end; !ec && folder != end; folder.increment(ec)) {
    if (!folder->is_directory(ec)) continue;
    std::error_code inner;
    for (fs::directory_iterator it(folder->path(), inner); !inner && it != end;
         it.increment(inner)) {
      struct stat st;
      const std::string path = it->path().string();
      if (::lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
      if (it->path().filename().string().starts_with(kTemporaryPrefix)) {
        if (now - int64_t(st.st_mtime) > kStaleTemporarySeconds) ::unlink(path.c_str());
        continue;
      }
      entries.push_back({int64_t(st.st_mtime), uint64_t(st.st_size), path});
      total += uint64_t(st.st_size);
    }
  }
  if (total <= max_bytes_) return;
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.mtime != b.mtime ? a.mtime < b.mtime : a.path < b.path;
  });
  for (const Entry& e : entries) {
    if (total <= max_bytes_) break;
    if (::unlink(e.path.c_str()) == 0) total -= e.bytes;
  }
}

}  // namespace meshlog
