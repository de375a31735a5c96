#include "cli/run_blame.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

#include "cli/command.hpp"
#include "cli/configured_read_limits.hpp"
#include "cli/read_config.hpp"
#include "cli/open_cache.hpp"
#include "cli/read_history.hpp"
#include "render/render_blame.hpp"
#include "util/errors.hpp"

namespace meshlog {

const char* const kBlameUsage =
    "usage: git meshlog blame [<options>] <path> [<rev>]\n"
    "\n"
    "    For every part of <path> at <rev> (default HEAD): the commit that added it and the\n"
    "    commit that last changed it, with the operation.\n"
    "\n"
    "    --format=<fmt>        text (default) or json\n"
    "    --color[=<when>]      colour: always, never or auto (default); --no-color\n"
    "    --lfs-fetch           fetch the Git LFS objects missing for these versions first\n"
    "                          (with `git lfs fetch`); also meshlog.lfsFetch\n"
    "    --no-cache            neither read nor store keyframes in .git/meshlog/cache;\n"
    "                          also meshlog.cache=false\n"
    "    -h                    show this help\n";

static FatalError blame_usage(const std::string& message) {
  return FatalError("error: " + message + "\n\n" + kBlameUsage, kExitUsage);
}

int run_blame(const std::vector<std::string>& args) {
  OutputFormat format = OutputFormat::text;
  ColorWhen color = ColorWhen::auto_;
  bool color_set = false;
  std::optional<bool> lfs_fetch, cache;
  std::vector<std::string> positional;
  bool options_done = false;
  // Accepted: --format=text|json (or `--format json`), --color, --color=<when>, --no-color,
  // --lfs-fetch, --no-lfs-fetch, --cache, --no-cache, -h, and `--` before a path that starts with '-'.
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (options_done || a.empty() || a[0] != '-' || a == "-") {
      positional.push_back(a);
    } else if (a == "--") {
      options_done = true;
    } else if (a == "-h" || a == "--help") {
      std::fputs(kBlameUsage, stdout);
      return 0;
    } else if (parse_output_option(args, i, color, format, kBlameUsage)) {
      color_set = color_set || a.starts_with("--color") || a == "--no-color";
    } else if (parse_lfs_option(a, lfs_fetch) || parse_cache_option(a, cache)) {
      // --lfs-fetch, --cache or their --no- forms, already applied
    } else {
      throw blame_usage(fmt::format("unknown option '{}'", a));
    }
  }
  if (positional.empty()) throw blame_usage("no path given");
  if (positional.size() > 2)
    throw blame_usage(fmt::format("too many arguments: '{}'", positional[2]));
  const std::string& user_path = positional[0];
  std::string rev = positional.size() == 2 ? positional[1] : "HEAD";

  char cwd[4096];
  if (!getcwd(cwd, sizeof cwd)) throw fatal("cannot read the current directory");
  Repository repo = open_repository("", git_environment_from_process());
  WalkOptions walk;
  walk.revisions = {rev};
  walk.path = repository_path(repo, cwd, user_path);
  if (walk.path.empty()) throw fatal(fmt::format("'{}' is a directory", user_path));

  // color.meshlog, then color.ui, and meshlog.*, as the log reads them (read_config).
  const Config config = read_config(&repo);
  color = configured_color(config, false, color, color_set);
  AnalysisOptions analysis;
  apply_analysis_config(config, analysis);
  std::unique_ptr<KeyframeCache> keyframes = open_keyframe_cache(repo, cache);
  Report report = read_history(repo, walk, analysis, lfs_fetch_wanted(repo, lfs_fetch), nullptr,
                               configured_read_limits(&repo), keyframes.get());
  if (report.frames.empty() || report.frames.back().deleted)
    throw fatal(fmt::format("path '{}' does not exist in '{}'", walk.path, rev));
  const FrameInfo& newest = report.frames.back();
  if (newest.status != "ok")
    throw fatal(
        fmt::format("cannot read '{}' at {}: {}", walk.path, newest.short_id, newest.error));

  std::vector<BlamedPart> parts = blame_parts(report);
  std::string out = format == OutputFormat::json
                        ? render_blame_json(report, parts)
                        : render_blame(report, parts, Style{use_color(color)});
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}

}  // namespace meshlog
