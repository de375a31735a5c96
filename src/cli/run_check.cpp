#include "cli/run_check.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <optional>
#include <set>

#include "cli/command.hpp"
#include "git/read_file_at.hpp"
#include "git/repository.hpp"
#include "history/analyze_report.hpp"
#include "history/check_part.hpp"
#include "history/load_frames.hpp"
#include "history/read_history.hpp"
#include "history/resolve_lfs.hpp"
#include "history/select_part.hpp"
#include "render/format_number.hpp"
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

// The known-good revision of a bisect in progress: the newest refs/bisect/good-* by commit time
// (git marks each good commit with its own ref; the newest is usually the closest to the bad
// one). Empty when there is none.
static std::string bisect_good(const Repository& repo) {
  git_reference_iterator* raw = nullptr;
  if (git_reference_iterator_glob_new(&raw, repo.get(), "refs/bisect/good-*") < 0) return {};
  std::unique_ptr<git_reference_iterator, Git2Free<git_reference_iterator_free>> it(raw);
  std::string best;
  int64_t best_time = std::numeric_limits<int64_t>::min();
  git_reference* ref = nullptr;
  while (git_reference_next(&ref, it.get()) == 0) {
    std::unique_ptr<git_reference, Git2Free<git_reference_free>> owned(ref);
    git_object* obj = nullptr;
    if (git_reference_peel(&obj, ref, GIT_OBJECT_COMMIT) < 0) continue;
    CommitHandle commit(reinterpret_cast<git_commit*>(obj));
    int64_t time = git_commit_time(commit.get());
    if (time > best_time) {
      best_time = time;
      best = git_reference_name(ref);
    }
  }
  return best;
}

// The components of the known-good keyframe the selector names (indices, ascending), with a label
// for each as the user would recognise it.
struct Selected {
  uint32_t component;
  std::string label;
};

static std::string name_of(const Keyframe& k, const Component& c) {
  return c.name >= 0 && size_t(c.name) < k.names.size() ? k.names[size_t(c.name)] : "";
}

static std::string component_label(const Keyframe& k, uint32_t c, const Scale& scale,
                                   std::optional<uint32_t> flow_id) {
  std::string label = "part";
  if (flow_id) label += fmt::format(" {}", *flow_id);
  std::string name = name_of(k, k.components[c]);
  if (!name.empty()) label += fmt::format(" \"{}\"", escape_text(name));
  return label + " at " + format_vec(k.components[c].centroid, scale);
}

static std::vector<Selected> select_components(Invocation& inv, const std::string& path,
                                               const CheckOptions& o, const Keyframe& good,
                                               const std::string& good_blob,
                                               const AnalysisOptions& analysis, bool lfs_fetch,
                                               KeyframeCache* cache) {
  std::vector<Selected> out;
  const Scale scale(good.scale, good.unit_exponent);
  if (o.selector.starts_with("@")) {
    std::optional<Vec3> p = parse_point(std::string_view(o.selector).substr(1));
    if (!p) throw usage_error(fmt::format("--part '{}': expected @x,y,z", o.selector));
    const int64_t pick = nearest_part(good, *p);
    if (pick < 0) throw fatal(fmt::format("--part: '{}' at {} has no parts", path, o.against));
    out.push_back({uint32_t(pick), component_label(good, uint32_t(pick), scale, std::nullopt)});
    return out;
  }
  uint32_t id = 0;
  auto [end, ec] = std::from_chars(o.selector.data(), o.selector.data() + o.selector.size(), id);
  if (ec == std::errc() && end == o.selector.data() + o.selector.size()) {
    // Flow ids depend on the history (§5 orders rows by first frame and length), so the id is
    // the one the log up to --against prints (with the same meshlog.* settings); its newest
    // version is the known-good one.
    WalkOptions walk;
    walk.revisions = {o.against};
    walk.path = path;
    Report history =
        read_history(inv.repo(), walk, analysis, lfs_fetch, nullptr, inv.read_limits(), cache);
    // The newest keyframe must be the known-good version itself for its component indices to
    // be those of `good`.
    if (history.keyframes.empty() || !history.frames.back().status.ok() ||
        history.frames.back().blob != good_blob)
      throw fatal(
          fmt::format("--part {}: cannot number the parts of '{}' at {}", id, path, o.against));
    const Timeline& t = history.timeline;
    size_t k = history.keyframes.size() - 1;
    for (size_t c = 0; c < t.flow_of[k].size(); ++c)
      if (t.flow_of[k][c] == id)
        out.push_back({uint32_t(c), component_label(good, uint32_t(c), scale, id)});
    if (out.empty())
      throw fatal(
          fmt::format("--part {}: no such part in '{}' at {} (ids run from 1 to {}; see "
                      "`git meshlog {} -- {}`)",
                      id, path, o.against, t.flows.size(), o.against, path));
    return out;
  }
  std::set<std::string> names;
  for (size_t c = 0; c < good.components.size(); ++c) {
    std::string n = name_of(good, good.components[c]);
    if (n == o.selector)
      out.push_back({uint32_t(c), component_label(good, uint32_t(c), scale, std::nullopt)});
    if (!n.empty()) names.insert(n);
  }
  if (out.empty()) {
    std::string known = list_names(names);
    throw fatal(fmt::format("--part '{}': no part of '{}' at {} has that name{}", o.selector, path,
                            o.against,
                            known.empty() ? " (the file names no parts)" : "; names: " + known));
  }
  return out;
}

// How the part changed beyond the allowances (check_part), in the log's words, or empty when it
// did not.
static std::string describe_change(const PartCheck& check, const Scale& scale) {
  std::vector<std::string> how;
  if (check.polycount_changed)
    how.push_back(fmt::format("polycount {} → {}", format_count(check.polygons_before),
                              format_count(check.polygons_after)));
  const PartComparison& cmp = check.comparison;
  if (cmp.identical) return check.polycount_changed ? how.front() : std::string();
  if (check.moved) how.push_back("moved by " + format_vec(cmp.translation, scale));
  if (cmp.degrees > 0) how.push_back(fmt::format("turned {:.3g}°", cmp.degrees));
  if (!cmp.same_shape) {
    how.push_back(check.resized ? fmt::format("resized, box {} → {}",
                                              format_vec(cmp.size_before, scale),
                                              format_vec(cmp.size_after, scale))
                                : fmt::format("reshaped, surface off by up to {}",
                                              format_length(cmp.distance, scale)));
  }
  std::string out;
  for (const std::string& h : how) out += (out.empty() ? "" : ", ") + h;
  return out;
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
  std::vector<FrameSource> sources;
  for (const FileAtRevision* f : {&*good, &*tested}) {
    FrameSource src;
    src.name = f->commit_id.substr(0, 7);
    src.file_name = path;
    src.key = f->blob_id;
    // The bytes are already here; libgit2 is touched only for files the model refers to.
    src.read = [f, &store] { return resolve_lfs(f->bytes, store); };
    src.cacheable = [f, &store] {
      std::optional<LfsPointer> pointer = parse_lfs_pointer(f->bytes);
      return !pointer || lfs_object_present(store, *pointer);
    };
    src.read_sibling = tree_siblings(repo, git_lock, f->commit_id, path);
    sources.push_back(std::move(src));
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
  std::vector<Selected> selected =
      select_components(inv, path, o, kg, good->blob_id, analysis, lfs_fetch, cache.get());

  // The two versions as one sequence, so correspondence finds the part even where it moved.
  analyze_report(report, analysis, cache.get());
  const Scale scale(kg.scale, kg.unit_exponent);
  int verdict = kCheckGood;
  std::string lines;
  for (const Selected& s : selected) {
    const PartCheck check = check_part(report, s.component, tolerance, o.polygons);
    std::string how = check.now ? describe_change(check, scale) : "missing";
    if (how.empty()) {
      lines += fmt::format("ok: {} unchanged in {}\n", s.label, tested_short);
    } else {
      verdict = kCheckBad;
      lines += fmt::format("bad: {} {} in {}\n", s.label, how, tested_short);
    }
  }
  if (!o.quiet) std::fputs(lines.c_str(), stdout);
  return verdict;
}

}  // namespace meshlog
