#include "cli/run_log.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <optional>

#include "cli/pager.hpp"
#include "cli/run_no_index.hpp"
#include "cli/subcommands.hpp"
#include "cli/write_pictures.hpp"
#include "git/history_graph.hpp"
#include "git/repository.hpp"
#include "git/walk_history.hpp"
#include "history/read_window.hpp"
#include "history/select_part.hpp"
#include "render/render_frame_warnings.hpp"
#include "render/render_history.hpp"
#include "render/render_json.hpp"
#include "render/render_timeline.hpp"
#include "util/errors.hpp"
#include "util/progress.hpp"
#include "util/run_child.hpp"

namespace meshlog {

namespace {

// Whether `man -w git-meshlog` finds the page (its output and errors go to /dev/null).
bool man_page_installed() {
  ChildOptions man;
  man.argv = {"man", "-w", "git-meshlog"};
  man.out = man.err = ChildOutput::discard;
  man.timeout_ms = 10 * 1000;
  return run_child(man).ok();
}

int log(Command cmd, Invocation& inv) {
  if (!cmd.start_dir.empty()) inv.change_dir(cmd.start_dir);
  const std::string start_dir = inv.dir();
  try {
    inv.repo();
  } catch (const FatalError& e) {
    // `git meshlog a.obj` outside a repository most likely meant the files themselves.
    std::error_code ec;
    bool is_file = !cmd.path.empty() && std::filesystem::is_regular_file(
                                            std::filesystem::path(start_dir) / cmd.path, ec);
    if (!is_file ||
        std::string_view(e.what()).find("not a git repository") == std::string_view::npos)
      throw;
    throw FatalError(fmt::format("{}\nhint: to read files outside a repository, use `git "
                                 "meshlog --no-index {}`",
                                 e.what(), cmd.path),
                     e.exit_code);
  }
  // As in git: the graph is drawn newest first only.
  if (cmd.graph && cmd.reverse) throw usage_error("options '--reverse' and '--graph' cannot be used together");
  if (cmd.graph && (cmd.view == LogView::timeline || cmd.format == OutputFormat::json ||
                    cmd.html || !cmd.png_dir.empty()))
    throw usage_error(
        "--graph draws beside the log; it takes no --timeline, --format=json, --html or --png");
  Repository& repo = inv.repo();
  apply_config(cmd, inv.config());

  WalkOptions walk;
  walk.revisions = cmd.revisions;
  walk.path = repository_path(repo, start_dir, cmd.path);
  if (walk.path.empty()) throw fatal(fmt::format("'{}' is a directory", cmd.path));
  walk.history = cmd.first_parent   ? HistoryMode::first_parent
                 : cmd.full_history ? HistoryMode::full
                                    : HistoryMode::simplified;
  walk.follow = cmd.follow;
  walk.skip = cmd.skip;
  walk.since = cmd.since;
  walk.until = cmd.until;
  ReadLimits limits = inv.read_limits();
  bool lfs_fetch = inv.lfs_fetch(cmd.lfs_fetch);
  std::unique_ptr<KeyframeCache> cache = inv.cache(cmd.cache);
  Report report;
  try {
    report = read_window(repo, walk, cmd.max_count, cmd.analysis, lfs_fetch,
                         progress_wanted(cmd.quiet), limits, cache.get());
  } catch (const FatalError& e) {
    // `git meshlog blam model.obj` reads "blam" as a revision: suggest the subcommand.
    const std::string_view what = e.what();
    if (cmd.revisions.empty() || what.find("bad revision '" + cmd.revisions[0] + "'") ==
                                     std::string_view::npos)
      throw;
    if (const Subcommand* sub = nearest_subcommand(cmd.revisions[0]))
      throw FatalError(fmt::format("{}\nhint: did you mean 'git meshlog {}'?", what, sub->name),
                       e.exit_code);
    throw;
  }
  if (!cmd.part.empty()) keep_only_parts(report, select_parts(report, cmd.part));
  if (cmd.verbose) std::fputs(render_frame_warnings(report).c_str(), stderr);

  Style style{use_color(cmd.color)};
  std::string out;
  bool pictures = write_pictures(
      report, {cmd.html, cmd.png_dir, walk.path, false, cmd.compress.value_or(true), cmd.z_up},
      out);
  if (pictures) {
    // The page or the picture files were written; `out` names them.
  } else if (cmd.format == OutputFormat::json) {
    out = render_json(report);
  } else if (cmd.view == LogView::timeline) {
    TimelineViewOptions t;
    t.compress = cmd.compress.value_or(true);
    t.width = terminal_width();
    out = render_timeline(report, t, style);
  } else {
    HistoryOptions h;
    h.view = cmd.view == LogView::oneline ? HistoryView::oneline
             : cmd.view == LogView::stat  ? HistoryView::stat
                                          : HistoryView::full;
    h.newest_first = !cmd.reverse;
    // -n alone never cuts a step off: the version before the window was read as context.
    h.range_limited =
        cmd.skip > 0 || !cmd.since.empty() || !cmd.until.empty() || !cmd.revisions.empty();
    std::optional<std::vector<GraphLine>> graph;
    if (cmd.graph) {
      bool renamed = false;
      for (const FrameInfo& f : report.frames) renamed |= !f.renamed_from.empty();
      graph = history_graph(repo, walk, cmd.max_count, h.view == HistoryView::oneline ? 1 : 3,
                            renamed);
      if (!graph) std::fprintf(stderr, "warning: `git log --graph` failed; no graph drawn\n");
      h.graph = graph ? &*graph : nullptr;
    }
    out = render_history(report, h, style);
  }
  // The page or the pictures' names are not paged.
  std::unique_ptr<Pager> pager;
  if (cmd.format == OutputFormat::text && !pictures) pager = inv.page(cmd.pager);
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}

}  // namespace

int run_log(Invocation& inv) {
  Command cmd = parse_command(inv.args());
  switch (cmd.kind) {
    case Command::Kind::help:
      std::fputs(kUsage, stdout);
      return 0;
    case Command::Kind::man:
      // `git meshlog --help` reaches us only when git did not open the page itself. Without
      // an installed page, man would exit 16 with "No manual entry": print the usage instead.
      if (man_page_installed()) execlp("man", "man", "git-meshlog", static_cast<char*>(nullptr));
      std::fputs(kUsage, stdout);
      return 0;
    case Command::Kind::version:
      std::printf("git-meshlog %s\n", MESHLOG_VERSION);
      return 0;
    case Command::Kind::no_index:
      return run_no_index(cmd, inv);
    case Command::Kind::log:
      break;
  }
  return log(std::move(cmd), inv);
}

}  // namespace meshlog
