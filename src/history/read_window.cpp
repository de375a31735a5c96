#include "history/read_window.hpp"

#include "history/read_history.hpp"
#include "util/progress.hpp"

namespace meshlog {

Report read_window(const Repository& repo, const WalkOptions& walk_options,
                   std::optional<size_t> max_count, const AnalysisOptions& options,
                   bool lfs_fetch, bool progress, const ReadLimits& limits,
                   KeyframeCache* cache) {
  WalkOptions walk = walk_options;
  // One version more than -n asks for, so that the oldest one shown has the step into it.
  walk.max_count = max_count ? std::optional<size_t>(*max_count + 1) : std::nullopt;
  Report report;
  {
    Progress counter(progress, "Reading keyframes");
    report = read_history(repo, walk, options, lfs_fetch, &counter, limits, cache);
  }
  // -n: the context is the newest readable version before the window. When the one before it
  // cannot be read (an LFS pointer, a broken file), look further back and read again from the
  // newest readable one found; the versions between it and the window stay hidden.
  for (size_t extra = 1; max_count && extra < 64;) {
    size_t n = *max_count, before = report.frames.size() > n ? report.frames.size() - n : 0;
    size_t readable = before;  // the newest readable frame before the window, if any
    for (size_t i = before; i-- > 0;)
      if (!report.frames[i].status.unreadable()) {
        readable = i;
        break;
      }
    if (before == 0 || readable == 0) break;  // none before, or the oldest read is the context
    if (readable < before) {
      walk.max_count = n + before - readable;
    } else if (before == extra) {
      extra *= 4;  // every version read before the window is unreadable: look further back
      walk.max_count = n + extra;
    } else {
      break;  // the history starts within what was read
    }
    report = read_history(repo, walk, options, lfs_fetch, nullptr, limits, cache);
    if (readable < before) break;
  }
  bool has_context = max_count && report.frames.size() > *max_count;
  for (size_t i = 0; has_context && i + *max_count < report.frames.size(); ++i)
    report.frames[i].context = true;
  return report;
}

}  // namespace meshlog
