#include "cli/run_cache.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <map>
#include <optional>

#include "cache/note_encoding.hpp"
#include "cli/command.hpp"
#include "cli/open_cache.hpp"
#include "git/notes.hpp"
#include "history/read_history.hpp"
#include "util/errors.hpp"
#include "util/format_bytes.hpp"

namespace meshlog {

const char* const kCacheUsage =
    "usage: git meshlog cache --export [<revision>] [--] <path>\n"
    "   or: git meshlog cache --import\n"
    "\n"
    "    --export              analyse <path>'s history as the log does (filling the keyframe\n"
    "                          cache) and write its versions' cache entries as notes on\n"
    "                          refs/notes/meshlog, one note per blob\n"
    "    --import              take the entries of refs/notes/meshlog made by this build into\n"
    "                          the keyframe cache (fetch them first:\n"
    "                          git fetch origin refs/notes/meshlog:refs/notes/meshlog)\n"
    "    -h                    show this help\n";

static constexpr Option kOptions[] = {
    flag_option("export"),
    flag_option("import"),
    kShortHelpOption,
    kHelpOption,
};
const std::span<const Option> kCacheOptions = kOptions;

namespace {

std::unique_ptr<KeyframeCache> writable_cache(Invocation& inv) {
  std::unique_ptr<KeyframeCache> cache = inv.cache(std::nullopt);
  if (!cache) throw fatal("the keyframe cache is off here (meshlog.cache = false)");
  return cache;
}

int export_notes(Invocation& inv, const std::vector<std::string>& positional) {
  if (positional.empty()) throw usage_error("no path given");
  if (positional.size() > 2)
    throw usage_error(fmt::format("too many arguments: '{}'", positional[2]));
  const Repository& repo = inv.repo();
  const std::string& user_path = positional.back();
  WalkOptions walk;
  walk.revisions = {positional.size() == 2 ? positional[0] : "HEAD"};
  walk.path = repository_path(repo, inv.dir(), user_path);
  if (walk.path.empty()) throw fatal(fmt::format("'{}' is a directory", user_path));
  AnalysisOptions analysis;
  apply_analysis_config(inv.config(), analysis);
  std::unique_ptr<KeyframeCache> cache = writable_cache(inv);
  Report report =
      read_history(repo, walk, analysis, false, nullptr, inv.read_limits(), cache.get());

  const std::map<std::string, std::string> before = read_notes(repo, kNotesRef);
  std::map<std::string, std::string> notes = before;
  size_t versions = 0, entries = 0;
  uint64_t bytes = 0;
  for (size_t k = 0; k < report.keyframes.size(); ++k) {
    const std::string& key = report.cache_keys[k];
    const std::string& blob = report.frames[report.analysed[k]].blob;
    if (key.empty() || blob.empty()) continue;
    auto old = notes.find(blob);
    VersionNote note = version_note(*cache, key, old == notes.end() ? nullptr : &old->second);
    if (note.text.empty()) continue;
    bytes += note.bytes;
    entries += note.entries;
    ++versions;
    notes[blob] = std::move(note.text);
  }
  if (versions == 0) {
    std::fputs("nothing to export: no version of the file is in the keyframe cache\n", stderr);
    return 0;
  }
  if (notes == before) {
    std::fprintf(stderr, "%s already holds the %zu cache entries of %zu versions of %s\n",
                 kNotesRef, entries, versions, walk.path.c_str());
    return 0;
  }
  write_notes(repo, kNotesRef, notes,
              fmt::format("git meshlog cache --export {}\n", walk.path));
  std::fprintf(stderr, "exported %zu cache entries (%s) for %zu versions of %s to %s\n", entries,
               format_bytes(bytes).c_str(), versions, walk.path.c_str(), kNotesRef);
  return 0;
}

int import_notes(Invocation& inv) {
  const Repository& repo = inv.repo();
  std::unique_ptr<KeyframeCache> cache = writable_cache(inv);
  size_t imported = 0, other_builds = 0, refused = 0;
  for (const auto& [object, text] : read_notes(repo, kNotesRef)) {
    const NoteImport note = import_note(*cache, object, text);
    imported += note.imported;
    other_builds += note.other_builds;
    refused += note.refused;
  }
  std::fprintf(stderr,
               "imported %zu cache entries from %s (%zu of other builds or settings left out, "
               "%zu not valid)\n",
               imported, kNotesRef, other_builds, refused);
  return 0;
}

}  // namespace

int run_cache(Invocation& inv) {
  std::optional<bool> exporting;
  std::vector<std::string> positional;
  // The options of kOptions in read_args' spellings, and `--` before a path that starts with '-'.
  ArgReader reader(inv.args(), kCacheOptions);
  while (std::optional<Arg> a = reader.next()) {
    if (!a->option) {
      positional.emplace_back(a->operand);
    } else if (a->is("h") || a->is("help")) {
      std::fputs(kCacheUsage, stdout);
      return 0;
    } else {
      const bool exp = a->is("export");
      if (exporting && *exporting != exp)
        throw usage_error("--export and --import exclude each other");
      exporting = exp;
    }
  }
  if (!exporting) throw usage_error("--export or --import is needed");
  if (*exporting) return export_notes(inv, positional);
  if (!positional.empty())
    throw usage_error(fmt::format("--import takes no arguments: '{}'", positional[0]));
  return import_notes(inv);
}

}  // namespace meshlog
