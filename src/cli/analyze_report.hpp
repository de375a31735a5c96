// analyze_report: runs the engine over a Report's keyframes, one history segment at a time.
#pragma once

#include "analysis/options.hpp"
#include "render/report.hpp"

namespace meshlog {

// A frame marked `deleted` (the commit removed the file) ends a segment; the next readable frame
// starts a new one. Each segment is analysed on its own and the timelines are joined: flow ids of
// a later segment follow those of the earlier ones, so no flow crosses a deletion.
// Precondition: report.frames, report.analysed and report.keyframes are filled (load_frames).
void analyze_report(Report& report, const AnalysisOptions& options);

}  // namespace meshlog
