// render_html: a Report as one self-contained HTML page — the §6.1 timeline in SVG, a WebGL2
// view of the selected version with the step's changes on the model, a slider and playback
// (§6), and each part's blame. Scripts, style and data are all inside the file: it opens from
// file:// with no network.
#pragma once

#include <cstdint>
#include <string>

#include "history/report.hpp"

namespace meshlog {

struct HtmlOptions {
  std::string title;     // the model's path, shown as the page's heading
  bool diff = false;     // two versions: the view offers overlay and side by side
  bool compress = true;  // rows as --timeline shows them (instances folded, unchanged hidden)
  bool z_up = false;     // the view stands the model on z rather than y (Report::z_up)
  uint64_t triangle_budget = 400000;  // distinct triangles stored before decimating (page_geometry)
};

// The page, for a report that analyze_report has analysed (any number of keyframes, also none).
std::string render_html(const Report& report, const HtmlOptions& options);

}  // namespace meshlog
