// render_timeline: the paper's timeline (§6.1) in a terminal — one row per flow, one column per
// step, a glyph per cell, a legend at the bottom.
#pragma once

#include <string>

#include "history/report.hpp"
#include "render/style.hpp"

namespace meshlog {

struct TimelineViewOptions {
  bool compress = true;  // §5.3: instances folded, independent steps merged, unchanged rows joined
  int width = 100;       // terminal columns; older columns fold behind a marker when too many
};

std::string render_timeline(const Report& report, const TimelineViewOptions& options,
                            const Style& style);

// Columns of the terminal on stdout (COLUMNS, then the tty), 100 when neither says.
int terminal_width();

}  // namespace meshlog
