#include "cli/run_no_index.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "cli/analyze_report.hpp"
#include "cli/configured_read_limits.hpp"
#include "cli/load_frames.hpp"
#include "cli/progress.hpp"
#include "cli/read_disk_file.hpp"
#include "render/render_json.hpp"
#include "render/render_log.hpp"
#include "render/render_timeline.hpp"
#include "util/errors.hpp"

namespace meshlog {

int run_no_index(const Command& cmd) {
  ReadLimits limits = configured_read_limits(nullptr);
  std::vector<FrameSource> sources;
  for (const std::string& path : cmd.files) {
    // A missing, unreadable or special path (a directory, /dev/zero, a FIFO) is the user's
    // typo, not a damaged keyframe: stop at once, like git.
    require_regular_file(path);
    FrameSource src;
    src.name = path;
    src.file_name = path;
    src.read = [path, &limits] { return read_disk_file(path, limits); };
    src.read_sibling = disk_siblings(path, limits);
    sources.push_back(std::move(src));
  }
  Report report;
  {
    Progress progress(progress_wanted(cmd.quiet), "Reading keyframes");
    load_frames(sources, cmd.analysis, report, &progress, limits);
  }
  analyze_report(report, cmd.analysis);

  Style style{use_color(cmd.color)};
  std::string out;
  if (cmd.format == OutputFormat::json) {
    out = render_json(report);
  } else if (cmd.view == LogView::timeline) {
    out = render_timeline(report, {cmd.compress.value_or(true), terminal_width()}, style);
  } else if (cmd.compress.value_or(false)) {
    out = render_compressed_log(report, style);
  } else {
    out = render_log(report, style);
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}

}  // namespace meshlog
