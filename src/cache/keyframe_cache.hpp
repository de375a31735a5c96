// KeyframeCache: each version's keyframe, and the comparisons into its parts, remembered between
// runs under <git common dir>/meshlog/cache/, the one place git-meshlog writes in a repository.
// Safe to delete at any time: a run with it prints what a run without it prints. An entry is
// keyed by the blob, the reader its file name picks, the read limits, the options that change a
// keyframe and the engine (engine_id.hpp), so a different build or setting never reads another's
// entries; it is written to a temporary file and renamed into place, so a reader sees a whole
// entry or none. The cache is bounded in size: after a run that stored something, the least
// recently used entries go until it fits. A repository we cannot write to (read-only, or owned
// by another user) is read from only, silently; a corrupt entry is a miss, and deleted.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "analysis/keyframe_wire.hpp"
#include "analysis/options.hpp"
#include "io/load_mesh.hpp"
#include "util/bytes.hpp"

namespace meshlog {

inline constexpr uint64_t kDefaultCacheBytes = uint64_t(512) << 20;  // meshlog.cacheSize

class KeyframeCache {
 public:
  // The cache in `dir`, holding at most about `max_bytes`. It need not exist yet: the first
  // store makes it (with its parents up to the git directory, which must exist).
  KeyframeCache(std::string dir, uint64_t max_bytes, bool writable);
  KeyframeCache(const KeyframeCache&) = delete;
  KeyframeCache& operator=(const KeyframeCache&) = delete;
  // Trims the cache to its bound when this run stored anything.
  ~KeyframeCache();

  // The key of `blob_id` read as `file_name` (its extension picks the reader) under `limits`
  // (a version read under other limits may read otherwise) with `options`.
  static std::string key(std::string_view blob_id, std::string_view file_name,
                         const ReadLimits& limits, const AnalysisOptions& options);

  // The key of the comparisons into the parts of the keyframe with key `key` (analyze_report).
  static std::string comparisons_key(const std::string& key) { return key + "comparisons\n"; }
  // The key of the matches of the keyframe with key `key` to the frames before it.
  static std::string matches_key(const std::string& key) { return key + "matches\n"; }
  // Whether `key` is one of this build's (its engine line is engine_id()).
  static bool ours(std::string_view key);

  // All four safe from several threads at once.
  std::optional<StoredKeyframe> find(const std::string& key, SurfacePool* pool);
  void store(const std::string& key, const StoredKeyframe& stored);
  // Any other entry, as bytes (the comparisons into a keyframe's parts: analyze_report); the
  // reader checks what it gets. erase() removes one found to be corrupt.
  std::optional<Bytes> read(const std::string& key);
  void write(const std::string& key, std::string_view bytes);
  void write(const std::string& key, const std::vector<std::string_view>& pieces);  // in order
  void erase(const std::string& key);

  // Evicts least recently used entries (by modification time, which find() renews) until the
  // entries take at most max_bytes; also removes temporary files a killed run left.
  void trim();

  const std::string& dir() const { return dir_; }

 private:
  std::string path_of(const std::string& key) const;
  void mark_used(const std::string& path);  // a read: recently used, when the cache is ours

  std::string dir_;
  uint64_t max_bytes_;
  std::atomic<bool> writable_;
  std::atomic<bool> stored_{false};
  std::atomic<uint64_t> counter_{0};
};

}  // namespace meshlog
