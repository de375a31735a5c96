// Command: the command line parsed into one value, dispatched by main.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/options.hpp"
#include "cli/read_args.hpp"

namespace meshlog {

enum class ColorWhen { auto_, always, never };
enum class OutputFormat { text, json };
enum class LogView { full, oneline, stat, timeline };

struct Command {
  enum class Kind { log, no_index, help, man, version } kind = Kind::help;

  // Analysis and output, shared by every kind. `*_set` says the user gave it on the command line,
  // so that git config (meshlog.*) fills only what was not.
  AnalysisOptions analysis;
  bool alpha_set = false, sigma_set = false, tolerance_set = false;
  OutputFormat format = OutputFormat::text;
  ColorWhen color = ColorWhen::auto_;
  bool color_set = false;
  std::optional<bool> compress;  // unset: the view's default
  // --html[=<file>]: the history as one HTML page, in <file> ("" for stdout); --png <dir>: one
  // picture per step in <dir> (empty: none).
  std::optional<std::string> html;
  std::string png_dir;
  std::optional<bool> z_up;  // --up=<y|z> for the pictures; unset: Report::z_up's guess

  // --no-index: the keyframes, oldest first.
  std::vector<std::string> files;

  // log: `git meshlog [<options>] [<revision-range>] [--] <path>`.
  std::string start_dir;               // -C <dir>
  std::vector<std::string> revisions;  // empty: HEAD
  std::string path;
  bool first_parent = false;  // --first-parent: wins over --full-history, as in git
  bool full_history = false;  // --full-history; neither: git log's history simplification
  bool graph = false;         // --graph: git's graph beside the log
  bool follow = true;
  std::optional<size_t> max_count;
  size_t skip = 0;
  std::string since, until;
  bool reverse = false;
  LogView view = LogView::full;
  std::string part;                    // --part selector, empty for all parts
  std::optional<bool> pager;           // --no-pager / --paginate; unset: when a terminal
  bool quiet = false;
  bool verbose = false;           // -v: the readers' warnings (an STL's padding) on stderr
  std::optional<bool> lfs_fetch;  // --lfs-fetch / --no-lfs-fetch; unset: meshlog.lfsFetch
  std::optional<bool> cache;      // --cache / --no-cache; unset: meshlog.cache
};

// The log's options (also --no-index's, -h, --help and --version), for read_args.
extern const std::span<const Option> kLogOptions;

// Parses argv[1..]. Throws FatalError (exit 129) for bad usage.
Command parse_command(const std::vector<std::string>& args);

// The options that more than one command takes, for their option tables.
inline constexpr Option kFormatOption = value_option("format");
inline constexpr Option kColorOption = optional_value_option("color", true);
inline constexpr Option kLfsFetchOption = flag_option("lfs-fetch", true);
// --cache / --no-cache: taken by every command that reads versions from a repository (the log,
// blame and check).
inline constexpr Option kCacheOption = flag_option("cache", true);
inline constexpr Option kNoPagerOption = flag_option("no-pager");
inline constexpr Option kPaginateOption = flag_option("paginate");
inline constexpr Option kHelpOption = flag_option("help");
inline constexpr Option kShortHelpOption = short_option('h');

// Applies the output options every printing command takes, in the spellings they accept:
// `--color`, `--color=<always|never|auto>`, `--no-color`; `--format=<text|json>` (or
// `--format <text|json>`). Returns whether `a` was one of them, after setting `format`, or
// `color` and `color_set`. A bad value throws FatalError (exit 129).
bool read_output_option(const Arg& a, OutputFormat& format, ColorWhen& color, bool& color_set);

// --no-pager and --paginate: returns whether `a` was one of them, after setting `pager`.
bool read_pager_option(const Arg& a, std::optional<bool>& pager);

// --html and --html=<file> (stdout: an empty string), --no-html: returns whether `a` was one of
// them, after setting `html`. `--html=` with no file throws FatalError (exit 129).
bool read_html_option(const Arg& a, std::optional<std::string>& html);

// Whether to colour stdout: --color, then NO_COLOR, TERM=dumb, and whether stdout is a terminal.
bool use_color(ColorWhen when);

// The usage text printed by -h and after a usage error.
extern const char* const kUsage;

}  // namespace meshlog
