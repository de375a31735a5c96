#include "cli/run_check.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <limits>
#include <mutex>
#include <optional>

#include "cli/command.hpp"
#include "git/bisect_good.hpp"
#include "git/read_file_at.hpp"
#include "git/repository.hpp"
#include "history/analyze_report.hpp"
#include "history/check_part.hpp"
#include "history/load_frames.hpp"
#include "history/resolve_lfs.hpp"
#include "history/revision_source.hpp"
#include "history/select_components.hpp"
#include "render/render_check.hpp"
#include "util/errors.hpp"
#include "util/escape_text.hpp"

namespace meshlog {

const char* const kCheckUsage =
    "usage: git meshlog check [<options>] <path> --part <selector> [--against <rev>]\n"
    "\n"
    "    Exit 0 when the part is present and unchanged in the version under test, 1 when it\n"
    "    is missing or changed (one line on stdout says how), 125 when that version cannot be\n"
    "    read (so `git bisect run` skips it), 128 on fatal errors, 129 on usage errors.\n"
    "\n"
    "    --part <selector>     a flow id (as `git meshlog <against> -- <path>` numbers it), a\n"
    "                          source name (every part of that name must pass), or @x,y,z (the\n"
    "                          part whose centroid is nearest), all taken at --against\n"
    "    --against <rev>       the known-good revision; during a bisect it defaults to the\n"
    "                          newest (by commit time) of refs/bisect/good-*\n"
    "    --rev <rev>           the version under test (default HEAD)\n"
    "    --tolerance <rel>     allowed move, turn and surface change, relative to the model\n"
    "                          size (bounding-box diagonal at --against), never below 0.001 in\n"
    "                          file units; default meshlog.tolerance, else 1e-4 (the log's\n"
    "                          --tolerance)\n"
    "    --polygons <n>        allowed change of the polygon count; default 0\n"
    "    --lfs-fetch           fetch the Git LFS objects missing for these versions first\n"
    "                          (with `git lfs fetch`); also meshlog.lfsFetch\n"
    "    --no-cache            neither read nor store keyframes in .git/meshlog/cache;\n"
    "                          also meshlog.cache=false\n"
    "    -q, --quiet           print nothing, only exit\n"
    "    -h                    show this help\n";

static constexpr Option kOptions[] = {
    value_option("part"),      value_option("against"),  value_option("rev"),
    value_option("tolerance"), value_option("polygons"), flag_option("quiet", false, 'q'),
    kLfsFetchOption,           kCacheOption,             kShortHelpOption,
    kHelpOption,
};
const std::span<const Option> kCheckOptions = kOptions;

struct CheckOptions {
  std::string path, selector, against, rev = "HEAD";
  std::optional<double> tolerance;  // unset: meshlog.tolerance, else the log's default
  uint64_t polygons = 0;
  bool quiet = false;
  std::optional<bool> lfs_fetch;  // unset: meshlog.lfsFetch
  std::optional<bool> cache;      // unset: meshlog.cache
};

// The options of kOptions in read_args' spellings; `--` before a path that starts with '-'.
static CheckOptions parse_check(const std::vector<std::string>& args, bool& help) {
  CheckOptions o;
  std::vector<std::string> positional;
  ArgReader reader(args, kCheckOptions);
  while (std::optional<Arg> a = reader.next()) {
    if (!a->option) {
      positional.emplace_back(a->operand);
    } else if (a->is("h") || a->is("help")) {
      help = true;
      return o;
    } else if (a->is("quiet")) {
      o.quiet = true;
    } else if (a->is("lfs-fetch")) {
      o.lfs_fetch = !a->negated;
    } else if (a->is("cache")) {
      o.cache = !a->negated;
    } else if (a->is("part")) {
      o.selector = a->text();
    } else if (a->is("against")) {
      o.against = a->text();
    } else if (a->is("rev")) {
      o.rev = a->text();
    } else if (a->is("tolerance")) {
      o.tolerance = a->number(0, std::numeric_limits<double>::infinity());
    } else if (a->is("polygons")) {
      o.polygons = a->count();
    }
  }
  if (positional.empty()) throw usage_error("no path given");
  if (positional.size() > 1)
    throw usage_error(fmt::format("too many arguments: '{}'", positional[1]));
  o.path = positional[0];
  if (o.selector.empty()) throw usage_error("--part <selector> is required");
  return o;
}

int run_check(Invocation& inv) {
  bool help = false;
  CheckOptions o = parse_check(inv.args(), help);
  if (help) {
    std::fputs(kCheckUsage, stdout);
    return 0;
  }
  const Repository& repo = inv.repo();
  std::string path = repository_path(repo, inv.dir(), o.path);
  if (path.empty()) throw fatal(fmt::format("'{}' is a directory", o.path));
  if (o.against.empty()) {
    o.against = bisect_good(repo);
    if (o.against.empty())
      throw usage_error("--against <rev> is required outside a bisect (no refs/bisect/good-*)");
  }

  std::optional<FileAtRevision> good = read_file_at(repo, o.against, path);
  if (!good) throw fatal(fmt::format("path '{}' does not exist in '{}'", path, o.against));
  std::optional<FileAtRevision> tested = read_file_at(repo, o.rev, path);
  std::string tested_short = tested ? tested->commit_id.substr(0, 7) : o.rev;
  auto skip = [&](const std::string& why) {
    if (!o.quiet) std::printf("skip: %s\n", escape_text(why).c_str());
    return kCheckSkip;
  };
  if (!tested) return skip(fmt::format("'{}' does not exist in {}", path, o.rev));

  // meshlog.* from `git -c` and the config files, as the log reads them; meshlog.tolerance is
  // also the default of --tolerance.
  AnalysisOptions analysis;
  apply_analysis_config(inv.config(), analysis);
  const double tolerance = o.tolerance.value_or(analysis.tolerance);
  LfsStore store = lfs_store(repo);
  bool lfs_fetch = inv.lfs_fetch(o.lfs_fetch);
  if (lfs_fetch) {
    fetch_lfs_objects(repo, store,
                      {{{good->commit_id, path}, parse_lfs_pointer(good->bytes)},
                       {{tested->commit_id, path}, parse_lfs_pointer(tested->bytes)}});
  }
  std::mutex git_lock;  // load_frames runs each version on its own thread
  const ReadLimits limits = inv.read_limits();
  const std::string good_blob = good->blob_id;
  std::vector<FrameSource> sources;
  for (FileAtRevision* f : {&*good, &*tested}) {
    std::string name = f->commit_id.substr(0, 7);
    sources.push_back(
        revision_source(repo, git_lock, std::move(*f), path, store, std::move(name), true));
  }
  Report report;
  std::unique_ptr<KeyframeCache> cache = inv.cache(o.cache);
  load_frames(sources, analysis, report, nullptr, limits, cache.get());
  if (!report.frames[0].status.ok())
    throw fatal(
        fmt::format("cannot read '{}' at {}: {}", path, o.against, report.frames[0].status.reason));
  if (!report.frames[1].status.ok())
    return skip(fmt::format("cannot read '{}' at {}: {}", path, tested_short,
                            report.frames[1].status.reason));
  const Keyframe& kg = report.keyframes[0];
  const std::vector<SelectedComponent> selected =
      select_components(repo, {path, o.against, good_blob, &kg}, o.selector, analysis, lfs_fetch,
                        limits, cache.get());

  // The two versions as one sequence, so correspondence finds the part even where it moved.
  analyze_report(report, analysis, cache.get());
  int verdict = kCheckGood;
  std::string lines;
  for (const SelectedComponent& s : selected) {
    const PartCheck check = check_part(report, s.component, tolerance, o.polygons);
    if (check.changed()) verdict = kCheckBad;
    lines += render_check_line(kg, s, check, tested_short);
  }
  if (!o.quiet) std::fputs(lines.c_str(), stdout);
  return verdict;
}

}  // namespace meshlog
