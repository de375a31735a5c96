// ComparisonMemo: compare_parts results remembered by what they were computed from, so that a
// run over a history already analysed registers no pair again. compare_parts is a pure function
// of the two surfaces (their bytes), the two parts' descriptors, its options and the model
// transform; an entry's key is a 128-bit hash of all of them, the surfaces taken by their
// content hash (SurfaceData::content). The keyframe cache keeps the entries of each keyframe
// (the comparisons into its parts) next to it, so they survive the run.
#pragma once

#include <optional>
#include <string>

#include "analysis/compare_parts.hpp"
#include "analysis/keyed_memo.hpp"

namespace meshlog {

// The key of one compare_parts call; nothing when a surface has no content hash (keyframes not
// built through a SurfacePool: tests, descriptors alone).
std::optional<MemoKey> memo_key(const PartSurface& before, const Component& old_part,
                                const PartSurface& after, const Component& new_part,
                                const CompareOptions& options, const Similarity& model);

// A PartComparison's bytes in a ComparisonMemo list (KeyedMemo's Wire).
struct ComparisonWire {
  static constexpr std::string_view kMagic = "MLC1";
  static constexpr size_t kLeastBytes = 2 + 8 * (9 + 3 * 6 + 2) + 8;  // without regions
  static constexpr bool kAllowInfinity = true;  // a verdict's distance may be infinite
  static void put(std::string& out, const PartComparison& c);
  static PartComparison get(NumberReader& r);
};

// Entries owned by the content hash of their new surface (SurfaceData::content).
using ComparisonMemo = KeyedMemo<PartComparison, ComparisonWire>;
using UseComparisonMemo = UseMemo<ComparisonMemo>;

// The memo compare_parts consults (UseComparisonMemo), or null.
inline ComparisonMemo* active_comparison_memo() {
  return UseComparisonMemo::active();
}

}  // namespace meshlog
