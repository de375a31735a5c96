#include "cli/run_diff.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <optional>

#include "cli/command.hpp"
#include "cli/write_pictures.hpp"
#include "git/read_file_at.hpp"
#include "git/repository.hpp"
#include "history/analyze_report.hpp"
#include "history/disk_source.hpp"
#include "history/load_frames.hpp"
#include "history/resolve_lfs.hpp"
#include "history/revision_source.hpp"
#include "render/render_diff.hpp"
#include "render/render_json.hpp"
#include "util/errors.hpp"
#include "util/escape_text.hpp"

namespace meshlog {

namespace {

constexpr Option kOptions[] = {
    kFormatOption,    kColorOption,   optional_value_option("html", true),
    flag_option("exit-code", true),   kLfsFetchOption,
    kNoPagerOption,   kPaginateOption, kShortHelpOption,
    kHelpOption,
};

struct DiffArgs {
  OutputFormat format = OutputFormat::text;
  ColorWhen color = ColorWhen::auto_;
  bool color_set = false;  // given on the command line: config does not apply
  bool exit_code = false;
  bool help = false;
  std::optional<bool> lfs_fetch;  // unset: meshlog.lfsFetch
  std::optional<bool> pager;      // --paginate / --no-pager; unset: pager.meshlog
  std::optional<std::string> html;  // --html[=<file>]: "" for stdout
  std::vector<std::string> operands;
};

// The options of kOptions in read_args' spellings, anywhere before `--`; git's external-diff
// call passes none. `--html` alone is stdout, `--html=<file>` a file, `--no-html` none.
DiffArgs parse_diff_args(const std::vector<std::string>& args) {
  DiffArgs d;
  ArgReader reader(args, kDiffOptions);
  while (std::optional<Arg> a = reader.next()) {
    if (!a->option) {
      d.operands.emplace_back(a->operand);
    } else if (a->is("h") || a->is("help")) {
      d.help = true;
    } else if (a->is("exit-code")) {
      d.exit_code = !a->negated;
    } else if (a->is("lfs-fetch")) {
      d.lfs_fetch = !a->negated;
    } else if (read_html_option(*a, d.html)) {
      // --html, --html=<file> or --no-html, already applied
    } else if (!read_output_option(*a, d.format, d.color, d.color_set)) {
      read_pager_option(*a, d.pager);
    }
  }
  return d;
}

// Whether `path` names something on disk; a directory is the user's mistake.
bool on_disk(const std::string& path) {
  std::error_code ec;
  auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) return false;
  if (std::filesystem::is_directory(st)) throw fatal(fmt::format("'{}' is a directory", path));
  return true;
}

// One keyframe named on the command line: a file on disk, or else `<rev>:<path>` read from the
// object database (the repository is opened only then). The path of `<rev>:<path>` is from the
// top of the tree, as in `git show`; one starting with ./ or ../ is from the current directory.
// A version stored in Git LFS is read from `store`, which the caller fills once the repository
// is open and before the source is read; `lfs` names the version, to fetch its object.
struct Operand {
  FrameSource source;
  std::optional<LfsCandidate> lfs;  // for <rev>:<path>
};

Operand keyframe_source(const std::string& spec, Invocation& inv, const LfsStore& store,
                        std::mutex& git_lock, const ReadLimits& limits) {
  if (spec == "/dev/null") return {empty_source(spec), std::nullopt};
  if (on_disk(spec)) return {disk_source(spec, spec, spec, limits), std::nullopt};
  size_t colon = spec.find(':');
  if (colon == std::string::npos)
    throw fatal(fmt::format("cannot read '{}': No such file or directory", spec));
  std::string rev = spec.substr(0, colon), path = spec.substr(colon + 1);
  if (rev.empty())
    throw fatal(fmt::format("'{}': the index is not supported; name a revision, as in HEAD{}",
                            spec, spec));
  if (path.empty()) throw fatal(fmt::format("'{}': no path after the revision", spec));
  const Repository& repo = inv.repo();
  std::string tree_path = path;
  if (path.starts_with("./") || path.starts_with("../"))
    tree_path = repository_path(repo, inv.dir(), path);
  std::optional<FileAtRevision> file = read_file_at(repo, rev, tree_path);
  if (!file) throw fatal(fmt::format("path '{}' does not exist in '{}'", tree_path, rev));
  // No key: the two sides may share the model's blob and differ in a file it refers to.
  LfsCandidate lfs{{file->commit_id, tree_path}, parse_lfs_pointer(file->bytes)};
  FrameSource src =
      revision_source(repo, git_lock, std::move(*file), tree_path, store, spec, false);
  return {std::move(src), std::move(lfs)};
}

}  // namespace

const std::span<const Option> kDiffOptions = kOptions;

int run_diff(Invocation& inv) {
  DiffArgs d = parse_diff_args(inv.args());
  if (d.help) {
    std::fputs(kDiffUsage, stdout);
    return 0;
  }
  // color.diff, then color.ui, and meshlog.*: from `git -c` (which git hands on to a textconv
  // and an external diff) or the config files (read_config).
  AnalysisOptions options;
  apply_analysis_config(inv.config(), options);
  Style style{inv.color(d.color, d.color_set, Invocation::ColorKey::diff)};
  const std::vector<std::string>& ops = d.operands;

  // git's external-diff calls: 7 arguments (path old-file old-hex old-mode new-file new-hex
  // new-mode), 9 for a rename or copy (… new-path metadata), and 1 (path) for an unmerged path.
  // The old and new files are temporary names that may lose the extension, so `path` picks the
  // reader. An unreadable side is printed, not fatal: a failing external diff stops git's diff.
  bool external = ops.size() == 7 || ops.size() == 9;
  if (ops.size() == 1 && std::getenv("GIT_DIFF_PATH_COUNTER")) {
    std::printf("* Unmerged path %s\n", escape_text(ops[0]).c_str());
    return 0;
  }
  if (!external && ops.size() != 2) {
    throw usage_error(ops.size() < 2
                          ? "expected two versions to compare, <old> <new>"
                          : fmt::format("expected 2 or 7 arguments, got {}", ops.size()));
  }

  ReadLimits limits = inv.read_limits();
  std::mutex git_lock;             // load_frames reads each side on its own thread
  std::vector<FrameSource> sources;
  LfsStore store;  // of the repository, for <rev>:<path> versions stored in Git LFS
  DiffSides sides;
  sides.external = external;
  if (external) {
    const std::string& path = ops[0];
    const std::string& new_path = ops.size() == 9 ? ops[7] : path;
    sides.path = path;
    sides.new_path = new_path;
    sides.added = ops[1] == "/dev/null";
    sides.deleted = ops[4] == "/dev/null";
    if (sides.added && sides.deleted) throw usage_error("both sides are /dev/null");
    for (int side = 0; side < 2; ++side) {
      const std::string& file = ops[side == 0 ? 1 : 4];
      if (file == "/dev/null") {
        sources.push_back(empty_source(side == 0 ? "a/" + path : "b/" + new_path));
        continue;
      }
      if (!on_disk(file))
        throw fatal(fmt::format("cannot read '{}': No such file or directory", file));
      sources.push_back(disk_source(side == 0 ? "a/" + path : "b/" + new_path, file,
                                    side == 0 ? path : new_path, limits));
    }
  } else {
    if (ops[0] == "/dev/null" && ops[1] == "/dev/null")
      throw usage_error("both sides are /dev/null");
    sides.added = ops[0] == "/dev/null";
    sides.deleted = ops[1] == "/dev/null";
    // The repository is opened for the first <rev>:<path>.
    Operand a = keyframe_source(ops[0], inv, store, git_lock, limits),
            b = keyframe_source(ops[1], inv, store, git_lock, limits);
    if (inv.has_repo()) {
      store = lfs_store(inv.repo());
      std::vector<LfsCandidate> lfs;
      for (const Operand* o : {&a, &b})
        if (o->lfs) lfs.push_back(*o->lfs);
      if (inv.lfs_fetch(d.lfs_fetch)) fetch_lfs_objects(inv.repo(), store, lfs);
    }
    sources.push_back(std::move(a.source));
    sources.push_back(std::move(b.source));
  }

  Report report;
  // A side that is a Git LFS pointer on disk opens the repository on its own reading thread
  // (read_disk). libgit2 stays initialised until both are done: when the count of sessions
  // drops to zero, libgit2 frees the error state of the thread that ends it and no other, so the
  // other thread's would leak.
  const Libgit2Session session;
  load_frames(sources, options, report, nullptr, limits);
  // An unreadable side is reported, in the text and as its frame's status in JSON, with exit 0:
  // a failing diff driver or difftool stops git's whole run.
  bool all_ok = true;
  for (const FrameInfo& f : report.frames) all_ok = all_ok && f.status.ok();
  if (all_ok && report.keyframes.size() == 2) analyze_report(report, options);

  std::string out;
  bool changed = true;  // git calls an external diff only for files that differ
  PictureRequest pictures;
  pictures.html = d.html;
  pictures.title = external ? ops[0] : ops[0] + " → " + ops[1];
  pictures.diff = true;
  if (d.html && all_ok && report.keyframes.size() == 2) {
    write_pictures(report, pictures, out);
    changed = render_step(report, style).changed;
  } else if (d.format == OutputFormat::json) {
    out = render_json(report);
    if (all_ok && report.keyframes.size() == 2) changed = render_step(report, style).changed;
  } else {
    DiffText text = render_diff(report, sides, style);
    out = std::move(text.text);
    changed = text.changed;
  }
  // The page, or the name of its file, is not paged.
  std::unique_ptr<Pager> pager;
  if (d.format == OutputFormat::text && !d.html) pager = inv.page(d.pager);
  std::fwrite(out.data(), 1, out.size(), stdout);
  return d.exit_code && changed ? 1 : 0;
}

}  // namespace meshlog
