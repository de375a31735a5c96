#include "cli/run_no_index.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "cli/write_pictures.hpp"
#include "history/read_files.hpp"
#include "history/select_part.hpp"
#include "render/render_frame_warnings.hpp"
#include "render/render_history.hpp"
#include "render/render_json.hpp"
#include "render/render_log.hpp"
#include "render/render_timeline.hpp"
#include "util/errors.hpp"
#include "util/progress.hpp"

namespace meshlog {

int run_no_index(const Command& given, Invocation& inv) {
  // meshlog.* and the colour from `git -c` and the config files around (read_config), as the
  // log reads them.
  Command cmd = given;
  apply_config(cmd, inv.config());
  Report report = read_files(cmd.files, cmd.analysis, inv.read_limits(), cmd.max_count,
                             progress_wanted(cmd.quiet));
  const bool has_context = !report.frames.empty() && report.frames[0].context;
  if (!cmd.part.empty()) keep_only_parts(report, select_parts(report, cmd.part));
  if (cmd.verbose) std::fputs(render_frame_warnings(report).c_str(), stderr);

  Style style{use_color(cmd.color)};
  std::string out;
  PictureRequest pictures{cmd.html, cmd.png_dir, cmd.files.back(), false,
                          cmd.compress.value_or(true), cmd.z_up};
  if (write_pictures(report, pictures, out)) {
    // The page or the picture files were written; `out` names them.
  } else if (cmd.format == OutputFormat::json) {
    out = render_json(report);
  } else if (cmd.view == LogView::timeline) {
    out = render_timeline(report, {cmd.compress.value_or(true), terminal_width()}, style);
  } else if (cmd.compress.value_or(false)) {
    out = render_compressed_log(report, style);
  } else if (cmd.view != LogView::full || cmd.reverse || cmd.max_count || has_context) {
    // The log's views, files in the place of commits: newest first unless --reverse.
    HistoryOptions h;
    h.view = cmd.view == LogView::oneline ? HistoryView::oneline
             : cmd.view == LogView::stat  ? HistoryView::stat
                                          : HistoryView::full;
    h.newest_first = !cmd.reverse;
    out = render_history(report, h, style);
  } else {
    out = render_log(report, style);
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}

}  // namespace meshlog
