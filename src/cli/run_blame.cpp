#include "cli/run_blame.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <mutex>

#include "cli/analyze_report.hpp"
#include "cli/command.hpp"
#include "cli/load_frames.hpp"
#include "git/lfs.hpp"
#include "git/read_blob.hpp"
#include "git/read_tree_file.hpp"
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
    "    -h                    show this help\n";

static FatalError blame_usage(const std::string& message) {
  return FatalError("error: " + message + "\n\n" + kBlameUsage, kExitUsage);
}

// "2024-03-01T12:00:00+01:00": the author's own clock, as git shows it.
static std::string iso_date(int64_t time, int offset_minutes) {
  time_t t = time_t(time + int64_t(offset_minutes) * 60);
  std::tm tm{};
  gmtime_r(&t, &tm);
  int off = offset_minutes < 0 ? -offset_minutes : offset_minutes;
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}{}{:02}:{:02}", tm.tm_year + 1900,
                     tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec,
                     offset_minutes < 0 ? '-' : '+', off / 60, off % 60);
}

static std::string dirname_of(const std::string& path) {
  size_t slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

Report analyse_history(const Repository& repo, const WalkOptions& walk,
                       const AnalysisOptions& options) {
  std::vector<Version> versions = walk_history(repo, walk);
  // One lock around libgit2 reads, as in the log: reads are cheap next to segmentation.
  std::mutex git_lock;
  std::string workdir = repo.workdir.empty() ? repo.git_dir : repo.workdir;
  std::vector<FrameSource> sources;
  for (const Version& v : versions) {
    FrameSource src;
    src.name = v.short_id;
    src.file_name = v.path;
    if (v.kind == VersionKind::deleted) {
      src.status = "deleted";
      src.error = "the commit removed the file";
    } else {
      src.key = v.blob_id;
      src.read = [&repo, &git_lock, &workdir, blob = v.blob_id] {
        std::string bytes;
        {
          std::lock_guard lock(git_lock);
          bytes = read_blob(repo, blob);
        }
        if (!is_lfs_pointer(bytes)) return bytes;
        if (auto content = lfs_smudge(workdir, bytes)) return *content;
        throw FrameStatus{"lfs-pointer", "a Git LFS pointer whose object is not here"};
      };
      src.read_sibling = [&repo, &git_lock, commit = v.commit_id,
                          dir = dirname_of(v.path)](std::string_view rel) {
        std::lock_guard lock(git_lock);
        return read_tree_file(repo, commit, dir + std::string(rel));
      };
    }
    sources.push_back(std::move(src));
  }
  Report report;
  load_frames(sources, options, report);
  for (size_t i = 0; i < versions.size(); ++i) {
    const Version& v = versions[i];
    FrameInfo& f = report.frames[i];
    f.name = v.short_id + " " + v.path;
    f.commit = v.commit_id;
    f.short_id = v.short_id;
    f.blob = v.blob_id;
    f.path = v.path;
    f.renamed_from = v.renamed_from;
    f.author = fmt::format("{} <{}>", v.author_name, v.author_email);
    f.date = iso_date(v.author_time, v.author_offset);
    f.subject = v.subject;
    f.deleted = v.kind == VersionKind::deleted;
  }
  analyze_report(report, options);
  return report;
}

int run_blame(const std::vector<std::string>& args) {
  OutputFormat format = OutputFormat::text;
  ColorWhen color = ColorWhen::auto_;
  std::vector<std::string> positional;
  bool options_done = false;
  // Accepted: --format=text|json (or `--format json`), --color, --color=<when>, --no-color, -h,
  // and `--` before a path that starts with '-'.
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (options_done || a.empty() || a[0] != '-' || a == "-") {
      positional.push_back(a);
    } else if (a == "--") {
      options_done = true;
    } else if (a == "-h" || a == "--help") {
      std::fputs(kBlameUsage, stdout);
      return 0;
    } else if (a == "--format" || a.starts_with("--format=")) {
      std::string v;
      if (a == "--format") {
        if (i + 1 == args.size()) throw blame_usage("option '--format' requires a value");
        v = args[++i];
      } else {
        v = a.substr(9);
      }
      if (v == "json")
        format = OutputFormat::json;
      else if (v == "text")
        format = OutputFormat::text;
      else
        throw blame_usage(fmt::format("invalid --format value '{}' (text or json)", v));
    } else if (a == "--color") {
      color = ColorWhen::always;
    } else if (a == "--no-color") {
      color = ColorWhen::never;
    } else if (a.starts_with("--color=")) {
      std::string when = a.substr(8);
      if (when == "always")
        color = ColorWhen::always;
      else if (when == "never")
        color = ColorWhen::never;
      else if (when == "auto")
        color = ColorWhen::auto_;
      else
        throw blame_usage(fmt::format("invalid --color value '{}'", when));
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

  Report report = analyse_history(repo, walk, AnalysisOptions{});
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
