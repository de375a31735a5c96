// ComparisonMemo: compare_parts results remembered by what they were computed from, so that a
// run over a history already analysed registers no pair again. compare_parts is a pure function
// of the two surfaces (their bytes), the two parts' descriptors, its options and the model
// transform; an entry's key is a 128-bit hash of all of them, the surfaces taken by their
// content hash (SurfaceData::content). The keyframe cache keeps the entries of each keyframe
// (the comparisons into its parts) next to it, so they survive the run.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "analysis/compare_parts.hpp"

namespace meshlog {

struct MemoKey {
  uint64_t a = 0, b = 0;
  bool operator==(const MemoKey&) const = default;
};

// The key of one compare_parts call; nothing when a surface has no content hash (keyframes not
// built through a SurfacePool: tests, descriptors alone).
std::optional<MemoKey> memo_key(const PartSurface& before, const Component& old_part,
                                const PartSurface& after, const Component& new_part,
                                const CompareOptions& options, const Similarity& model);

class ComparisonMemo {
 public:
  // Both safe from several threads at once.
  std::optional<PartComparison> find(const MemoKey& key) const;
  void insert(const MemoKey& key, uint64_t after_content, const PartComparison& value);

  // The entries whose new surface is one of `contents`, as bytes for a cache entry; `fresh_only`
  // says whether to skip when none of them was computed in this run (nothing new to store).
  std::optional<std::string> encode(const std::unordered_set<uint64_t>& contents,
                                    bool fresh_only) const;
  // Adds the entries of `bytes` (from encode); false, adding nothing, when they are not exactly
  // a well-formed list (a corrupt cache entry).
  bool decode(std::string_view bytes);

  size_t size() const;

 private:
  struct Entry {
    uint64_t after_content;
    PartComparison value;
    bool fresh;
  };
  struct KeyHash {
    size_t operator()(const MemoKey& k) const { return size_t(k.a ^ (k.b * 0x9e3779b97f4a7c15ull)); }
  };
  mutable std::mutex mutex_;
  std::unordered_map<MemoKey, Entry, KeyHash> entries_;
};

// The memo compare_parts consults while one of these is alive (on every thread); none otherwise.
class UseComparisonMemo {
 public:
  explicit UseComparisonMemo(ComparisonMemo* memo);
  ~UseComparisonMemo();
  UseComparisonMemo(const UseComparisonMemo&) = delete;
  UseComparisonMemo& operator=(const UseComparisonMemo&) = delete;

 private:
  ComparisonMemo* previous_;
};

ComparisonMemo* active_comparison_memo();

}  // namespace meshlog
