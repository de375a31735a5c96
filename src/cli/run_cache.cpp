#include "cli/run_cache.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <map>
#include <optional>

#include "analysis/comparison_memo.hpp"
#include "analysis/keyframe_wire.hpp"
#include "cli/command.hpp"
#include "cli/open_cache.hpp"
#include "git/notes.hpp"
#include "history/read_history.hpp"
#include "util/base64.hpp"
#include "util/byte_wire.hpp"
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

// A note: this header line, then base64 of "MLN1", a count and (key, bytes) pairs.
constexpr std::string_view kNoteHeader = "git-meshlog cache 1\n";
constexpr std::string_view kBundleMagic = "MLN1";

using Entries = std::map<std::string, std::string>;  // cache key -> entry bytes

std::string encode_note(const Entries& entries) {
  std::string bundle(kBundleMagic);
  put<uint64_t>(bundle, entries.size());
  for (const auto& [key, bytes] : entries) {
    put_string(bundle, key);
    put<uint64_t>(bundle, bytes.size());
    bundle += bytes;
  }
  return std::string(kNoteHeader) + base64_lines(bundle);
}

// Nothing when the text is not a whole note of ours.
std::optional<Entries> decode_note(std::string_view text) {
  if (!text.starts_with(kNoteHeader)) return std::nullopt;
  std::optional<std::string> bundle = base64_decode(text.substr(kNoteHeader.size()));
  if (!bundle || !std::string_view(*bundle).starts_with(kBundleMagic)) return std::nullopt;
  ByteReader r{std::string_view(*bundle).substr(kBundleMagic.size())};
  const uint64_t n = r.count(12);
  Entries entries;
  for (uint64_t i = 0; i < n && r.ok; ++i) {
    std::string key = r.string();
    const uint64_t size = r.count(1);
    if (!r.ok) break;
    entries[std::move(key)] = std::string(r.in.substr(0, size));
    r.in.remove_prefix(size);
  }
  if (!r.ok || !r.in.empty()) return std::nullopt;
  return entries;
}

// Whether `bytes` are a good entry for `key`, as the log would read it.
bool valid_entry(const std::string& key, const std::string& bytes) {
  const std::string_view k = key;
  if (k.ends_with("comparisons\n")) return ComparisonMemo().decode(bytes);
  return decode_keyframe(bytes, key).has_value();
}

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
    Entries mine;
    for (const std::string& entry : {key, KeyframeCache::comparisons_key(key)})
      if (std::optional<std::string> b = cache->read(entry); b && valid_entry(entry, *b))
        mine[entry] = std::move(*b);
    if (mine.empty()) continue;  // not stored (over the cache's bound, or not cacheable)
    // Entries of other builds or settings already in the note stay.
    if (auto it = notes.find(blob); it != notes.end())
      if (std::optional<Entries> old = decode_note(it->second))
        for (auto& [entry, b] : *old) mine.emplace(entry, std::move(b));
    for (const auto& [entry, b] : mine) bytes += b.size();
    entries += mine.size();
    ++versions;
    notes[blob] = encode_note(mine);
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
    std::optional<Entries> entries = decode_note(text);
    if (!entries) {
      ++refused;
      continue;
    }
    const std::string prefix = "blob " + object + "\n";
    for (const auto& [key, bytes] : *entries) {
      if (!key.starts_with(prefix)) {
        ++refused;  // an entry for another blob than the one the note is on
      } else if (!KeyframeCache::ours(key)) {
        ++other_builds;
      } else if (!valid_entry(key, bytes)) {
        ++refused;
      } else {
        cache->write(key, bytes);
        ++imported;
      }
    }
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
