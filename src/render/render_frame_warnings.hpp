// render_frame_warnings: `-v` — what the readers tolerated in each version, as git-style warning
// lines for stderr.
#pragma once

#include <string>

#include "history/report.hpp"

namespace meshlog {

// One `warning: <frame>: <what was tolerated>` line, newline-terminated, for each shown version
// (not -n's context) whose reader tolerated something (FrameInfo::warning), bytes from files
// escaped; empty when there is none.
std::string render_frame_warnings(const Report& report);

}  // namespace meshlog
