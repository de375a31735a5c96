// KeyedMemo: the results of a pure function of the analysis, remembered by a 128-bit hash of
// its inputs, so that a run over a history already analysed does not compute them again. Each
// entry names the owner it is stored with in the keyframe cache (a content hash of one
// keyframe, or of one part's surface), so a cache entry holds the results that lead into one
// keyframe. ComparisonMemo (compare_parts) and MatchMemo (correspond's frame matching) are two.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "util/byte_wire.hpp"
#include "util/hash.hpp"

namespace meshlog {

struct MemoKey {
  uint64_t a = 0, b = 0;
  bool operator==(const MemoKey&) const = default;
};

// The two 64-bit hashes of a key's bytes.
inline MemoKey memo_key_of(std::string_view bytes) {
  return {hash_bytes(bytes.data(), bytes.size()),
          hash_bytes(bytes.data(), bytes.size(), 0x2545f4914f6cdd1dull)};
}

// Wire: how one Value is written (Wire::put) and read back (Wire::get, from a NumberReader that
// has checked every count); Wire::kMagic opens a list, Wire::kLeastBytes is the fewest bytes of
// an entry beside its key and owner, and Wire::kAllowInfinity whether its numbers may be infinite.
template <class Value, class Wire>
class KeyedMemo {
 public:
  // All safe from several threads at once.
  std::optional<Value> find(const MemoKey& key) const {
    // A warm run's lookups all hit: they need not wait on each other.
    std::shared_lock lock(mutex_);
    auto it = entries_.find(key);
    if (it == entries_.end()) return std::nullopt;
    return it->second.value;
  }
  void insert(const MemoKey& key, uint64_t owner, const Value& value) {
    std::lock_guard lock(mutex_);
    entries_.emplace(key, Entry{owner, value, true});
  }
  size_t size() const {
    std::shared_lock lock(mutex_);
    return entries_.size();
  }
  // Whether an entry was computed in this run (inserted, not decoded): something to store.
  bool any_fresh() const {
    std::shared_lock lock(mutex_);
    for (const auto& [key, entry] : entries_)
      if (entry.fresh) return true;
    return false;
  }

  // The entries whose owner is one of `owners`, as bytes for a cache entry; `fresh_only` says
  // whether to give nothing when none of them was computed in this run (nothing new to store).
  std::optional<std::string> encode(const std::unordered_set<uint64_t>& owners,
                                    bool fresh_only) const {
    std::shared_lock lock(mutex_);
    if (fresh_only && std::none_of(entries_.begin(), entries_.end(), [&](const auto& e) {
          return e.second.fresh && owners.count(e.second.owner);
        }))
      return std::nullopt;  // found before anything is written: a warm run writes nothing
    std::string out(Wire::kMagic);
    uint64_t count = 0;
    std::string body;
    for (const auto& [key, entry] : entries_) {
      if (!owners.count(entry.owner)) continue;
      put<uint64_t>(body, key.a);
      put<uint64_t>(body, key.b);
      put<uint64_t>(body, entry.owner);
      Wire::put(body, entry.value);
      ++count;
    }
    put<uint64_t>(out, count);
    out += body;
    put<uint64_t>(out, hash_bytes(out.data(), out.size()));
    return out;
  }

  // Adds the entries of `bytes` (from encode); false, adding nothing, when they are not exactly
  // a well-formed list (a corrupt cache entry).
  bool decode(std::string_view bytes) {
    if (bytes.size() < Wire::kMagic.size() + 16 || !bytes.starts_with(Wire::kMagic)) return false;
    const std::string_view body = bytes.substr(0, bytes.size() - 8);
    uint64_t sum;
    std::memcpy(&sum, bytes.data() + body.size(), 8);
    if (sum != hash_bytes(body.data(), body.size())) return false;
    NumberReader r;
    r.allow_infinity = Wire::kAllowInfinity;
    r.in = body.substr(Wire::kMagic.size());
    const uint64_t n = r.count(3 * 8 + Wire::kLeastBytes);
    std::vector<std::pair<MemoKey, Entry>> read;
    read.reserve(n);
    for (uint64_t i = 0; i < n && r.ok; ++i) {
      MemoKey key{r.get<uint64_t>(), r.get<uint64_t>()};
      const uint64_t owner = r.get<uint64_t>();
      read.push_back({key, Entry{owner, Wire::get(r), false}});
    }
    if (!r.ok || !r.numbers_ok || !r.in.empty()) return false;
    std::lock_guard lock(mutex_);
    for (auto& [key, entry] : read) entries_.emplace(key, std::move(entry));
    return true;
  }

 private:
  struct Entry {
    uint64_t owner;
    Value value;
    bool fresh;
  };
  struct KeyHash {
    size_t operator()(const MemoKey& k) const {
      return size_t(k.a ^ (k.b * 0x9e3779b97f4a7c15ull));
    }
  };
  mutable std::shared_mutex mutex_;
  std::unordered_map<MemoKey, Entry, KeyHash> entries_;
};

// The memo of its kind that the analysis consults while one of these is alive (on every thread);
// active() is null otherwise.
template <class Memo>
class UseMemo {
 public:
  explicit UseMemo(Memo* memo) : previous_(active_.exchange(memo)) {}
  ~UseMemo() { active_.store(previous_); }
  UseMemo(const UseMemo&) = delete;
  UseMemo& operator=(const UseMemo&) = delete;
  static Memo* active() { return active_.load(); }

 private:
  inline static std::atomic<Memo*> active_{nullptr};
  Memo* previous_;
};

}  // namespace meshlog
