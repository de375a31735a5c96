// MatchMemo: correspond's matching of one frame to the frame before it, remembered by what it
// was computed from, so that a run over a history already analysed matches no pair of frames
// again (the comparisons' counterpart: comparison_memo). match_frames is a pure function of the
// two keyframes (their parts' descriptors and surfaces) and the options; an entry's key is a
// 128-bit hash of all of them, the surfaces taken by their content hash. The keyframe cache keeps
// each pair's entry next to the newer keyframe (analyze_report).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/keyed_memo.hpp"
#include "analysis/keyframe.hpp"
#include "analysis/options.hpp"
#include "analysis/timeline.hpp"

namespace meshlog {

// One frame matched to the one before it: prev_of[c] is the earlier frame's part that part c
// continues (-1: none), and `model` the whole model's transform between them, when one was fit.
struct FrameMatch {
  std::vector<int32_t> prev_of;
  std::optional<Similarity> model;
};

// A hash of every field of a keyframe that matching reads, surfaces by their content hash; 0
// when a surface has none (keyframes not built through a SurfacePool: tests).
uint64_t match_digest(const Keyframe& frame);

// The key of matching `cur` (digest) to `prev` (digest) under `options`; nothing when a digest
// is 0.
std::optional<MemoKey> match_key(uint64_t cur, uint64_t prev, const AnalysisOptions& options);

// A FrameMatch's bytes in a MatchMemo list (KeyedMemo's Wire).
struct MatchWire {
  static constexpr std::string_view kMagic = "MLM1";
  static constexpr size_t kLeastBytes = 8 + 1;  // a frame without parts, matched without a model
  static constexpr bool kAllowInfinity = false;
  static void put(std::string& out, const FrameMatch& m);
  static FrameMatch get(NumberReader& r);
};

// Entries owned by the match_digest of their newer frame.
using MatchMemo = KeyedMemo<FrameMatch, MatchWire>;
using UseMatchMemo = UseMemo<MatchMemo>;

// The memo correspond consults (UseMatchMemo), or null.
inline MatchMemo* active_match_memo() {
  return UseMatchMemo::active();
}

}  // namespace meshlog
