// read_files: model files named on the command line, oldest first, loaded and analysed as the
// versions of one history — the Report that `git meshlog --no-index` renders. No repository.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "analysis/options.hpp"
#include "history/report.hpp"
#include "io/load_mesh.hpp"

namespace meshlog {

// Every path is checked before any is read (require_regular_file: a missing, unreadable or
// special path throws FatalError at once). max_count (-n) keeps the newest max_count files and
// reads the one before them as context for the first step (FrameInfo::context), as the log does.
// Each frame's short_id is its file name, which the log's header prints. progress: show the
// "Reading keyframes" counter (progress_wanted). `limits` bounds what each file may cost.
Report read_files(const std::vector<std::string>& files, const AnalysisOptions& options,
                  const ReadLimits& limits, std::optional<size_t> max_count, bool progress);

}  // namespace meshlog
