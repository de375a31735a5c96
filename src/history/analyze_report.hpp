// analyze_report: runs the engine over a Report's keyframes along the history graph.
#pragma once

#include "analysis/options.hpp"
#include "cache/keyframe_cache.hpp"
#include "history/report.hpp"

namespace meshlog {

// Each analysed frame's step is computed against the analysed frame its base leads to
// (FrameInfo::base, passing over deleted and unreadable versions, so a file added back is
// compared with its version before the deletion); that frame becomes FrameInfo::step_from. The
// graph is cut into chains of such steps (a straight history is one chain, a branch is one more
// chain starting at its fork point); each chain is analysed on its own and the timelines are
// joined, so a part is the same flow on every branch that keeps it.
// Precondition: report.frames (with base), report.analysed and report.keyframes are filled
// (load_frames), and every base points to an earlier frame.
// With a cache, the comparisons of matched parts (compare_parts) made in earlier runs are taken
// from it, and the new ones stored with the keyframe they lead into (Report::cache_keys).
void analyze_report(Report& report, const AnalysisOptions& options,
                    KeyframeCache* cache = nullptr);

}  // namespace meshlog
