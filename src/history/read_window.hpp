// read_window: the log's read of a history under -n — the newest n versions of the walk, and
// before them the version the oldest one's step is computed from, read as context.
#pragma once

#include <cstddef>
#include <optional>

#include "analysis/options.hpp"
#include "cache/keyframe_cache.hpp"
#include "git/repository.hpp"
#include "git/walk_history.hpp"
#include "history/report.hpp"
#include "io/load_mesh.hpp"

namespace meshlog {

// read_history of `walk` (its max_count is not used) limited to max_count versions (unset: the
// whole walk, no context), plus the context: the newest readable version before the window.
// When the ones just before the window cannot be read (an LFS pointer, a broken file), it looks
// further back and reads again from the newest readable one found; the versions between it and
// the window stay hidden. Every frame before the window is marked FrameInfo::context. progress:
// show the "Reading keyframes" counter for the first read (progress_wanted). Throws what
// read_history throws.
Report read_window(const Repository& repo, const WalkOptions& walk,
                   std::optional<size_t> max_count, const AnalysisOptions& options,
                   bool lfs_fetch, bool progress, const ReadLimits& limits,
                   KeyframeCache* cache);

}  // namespace meshlog
