#include "cli/run_blame.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "cli/command.hpp"
#include "history/blame_parts.hpp"
#include "history/read_history.hpp"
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
    "    --no-pager            do not pipe the text into a pager (--paginate: do)\n"
    "    --no-cache            neither read nor store keyframes in .git/meshlog/cache;\n"
    "                          also meshlog.cache=false\n"
    "    -h                    show this help\n";

static constexpr Option kOptions[] = {
    kFormatOption,   kColorOption,     kLfsFetchOption, kCacheOption,
    kNoPagerOption,  kPaginateOption,  kShortHelpOption, kHelpOption,
};
const std::span<const Option> kBlameOptions = kOptions;

int run_blame(Invocation& inv) {
  OutputFormat format = OutputFormat::text;
  ColorWhen color = ColorWhen::auto_;
  bool color_set = false;
  std::optional<bool> lfs_fetch, cache, pager;
  std::vector<std::string> positional;
  // The options of kOptions in read_args' spellings, and `--` before a path that starts with '-'.
  ArgReader reader(inv.args(), kBlameOptions);
  while (std::optional<Arg> a = reader.next()) {
    if (!a->option) {
      positional.emplace_back(a->operand);
    } else if (a->is("h") || a->is("help")) {
      std::fputs(kBlameUsage, stdout);
      return 0;
    } else if (a->is("lfs-fetch")) {
      lfs_fetch = !a->negated;
    } else if (a->is("cache")) {
      cache = !a->negated;
    } else if (!read_output_option(*a, format, color, color_set)) {
      read_pager_option(*a, pager);
    }
  }
  if (positional.empty()) throw usage_error("no path given");
  if (positional.size() > 2)
    throw usage_error(fmt::format("too many arguments: '{}'", positional[2]));
  const std::string& user_path = positional[0];
  std::string rev = positional.size() == 2 ? positional[1] : "HEAD";

  Repository& repo = inv.repo();
  WalkOptions walk;
  walk.revisions = {rev};
  walk.path = repository_path(repo, inv.dir(), user_path);
  if (walk.path.empty()) throw fatal(fmt::format("'{}' is a directory", user_path));

  // color.meshlog, then color.ui, and meshlog.*, as the log reads them (read_config).
  const bool colored = inv.color(color, color_set);
  AnalysisOptions analysis;
  apply_analysis_config(inv.config(), analysis);
  std::unique_ptr<KeyframeCache> keyframes = inv.cache(cache);
  Report report = read_history(repo, walk, analysis, inv.lfs_fetch(lfs_fetch), nullptr,
                               inv.read_limits(), keyframes.get());
  if (report.frames.empty() || report.frames.back().status.deleted())
    throw fatal(fmt::format("path '{}' does not exist in '{}'", walk.path, rev));
  const FrameInfo& newest = report.frames.back();
  if (!newest.status.ok())
    throw fatal(fmt::format("cannot read '{}' at {}: {}", walk.path, newest.short_id,
                            newest.status.reason));

  std::vector<BlamedPart> parts = blame_parts(report);
  std::string out = format == OutputFormat::json ? render_blame_json(report, parts)
                                                 : render_blame(report, parts, Style{colored});
  std::unique_ptr<Pager> paged;
  if (format == OutputFormat::text) paged = inv.page(pager);
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}

}  // namespace meshlog
