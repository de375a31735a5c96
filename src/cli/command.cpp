#include "cli/command.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string_view>

#include "util/errors.hpp"

namespace meshlog {

const char* const kUsage =
    "usage: git meshlog [<options>] [<revision-range>] [--] <path>\n"
    "   or: git meshlog --no-index [<options>] <file>...\n"
    "   or: git meshlog (diff | summary | blame | check | setup | cache) ...   (each with -h)\n"
    "\n"
    "    -n, --max-count=<n>   show at most the <n> newest versions\n"
    "    --skip=<n>            skip the <n> newest versions\n"
    "    --since=<date>, --until=<date>\n"
    "                          only versions committed in that time (also --after, --before)\n"
    "    --reverse             oldest version first\n"
    "    --first-parent        follow only the first parent of merges\n"
    "    --full-history        every parent of every merge, as git log --full-history\n"
    "    --graph               git's history graph beside the log\n"
    "    --no-follow           stop where the file was renamed\n"
    "    --oneline             one line per version with a count of each operation\n"
    "    --stat                parts and polygons before and after per version\n"
    "    --timeline            the part timeline drawn in the terminal\n"
    "    --part=<selector>     only one part: flow id, source name, or @x,y,z\n"
    "    --no-index            analyse the given files as keyframes, oldest first\n"
    "    --format=<text|json>  output format (default text)\n"
    "    --html[=<file>]       the history as one HTML page (timeline, 3D view, playback),\n"
    "                          to <file> or stdout\n"
    "    --png=<dir>           one PNG per step in <dir>: before | after, changes in colour\n"
    "    --up=<y|z>            the up axis of the page and the PNGs (default: guessed)\n"
    "    --compress            compress the timeline (§5.3); --no-compress for every step\n"
    "    --color[=<when>]      colour: always, never or auto (default); --no-color\n"
    "    --no-pager            do not pipe the output into a pager\n"
    "    -q, --quiet           no progress on stderr\n"
    "    -v, --verbose         what a reader tolerated (an STL's padding) on stderr\n"
    "    --lfs-fetch           fetch the Git LFS objects missing for these versions first\n"
    "                          (with `git lfs fetch`); also meshlog.lfsFetch\n"
    "    --no-cache            neither read nor store keyframes in .git/meshlog/cache;\n"
    "                          also meshlog.cache=false\n"
    "    --alpha=<a>           weight of shape against location in matching, 0..1 (0.3)\n"
    "    --sigma=<s>           repeated-copy tolerance, relative to model size (0.0001)\n"
    "    --tolerance=<t>       same shape, no move, no turn below this, relative to model size\n"
    "                          (0.0001; never below 0.001 in file units)\n"
    "    -C <dir>              run as if started in <dir>\n"
    "    -h                    this help; --help opens the manual\n"
    "    --version             print the version\n";

bool use_color(ColorWhen when) {
  if (when == ColorWhen::always) return true;
  if (when == ColorWhen::never) return false;
  const char* no_color = std::getenv("NO_COLOR");
  if (no_color && *no_color) return false;
  const char* term = std::getenv("TERM");
  if (term && std::strcmp(term, "dumb") == 0) return false;
  return isatty(STDOUT_FILENO);
}

bool parse_output_option(const std::vector<std::string>& args, size_t& i, ColorWhen& color,
                         OutputFormat& format, const char* usage) {
  auto bad = [&](const std::string& message) {
    return FatalError("error: " + message + (usage ? std::string("\n\n") + usage : ""),
                      kExitUsage);
  };
  std::string_view a = args[i];
  if (a == "--color" || a == "--no-color") {
    color = a == "--color" ? ColorWhen::always : ColorWhen::never;
    return true;
  }
  if (a.starts_with("--color=")) {
    std::string_view when = a.substr(8);
    if (when == "always") color = ColorWhen::always;
    else if (when == "never") color = ColorWhen::never;
    else if (when == "auto") color = ColorWhen::auto_;
    else throw bad(fmt::format("invalid --color value '{}' (always, never or auto)", when));
    return true;
  }
  if (a == "--format" || a.starts_with("--format=")) {
    std::string_view value;
    if (a == "--format") {
      if (i + 1 >= args.size()) throw bad("option '--format' needs a value");
      value = args[++i];
    } else {
      value = a.substr(9);
    }
    if (value == "json") format = OutputFormat::json;
    else if (value == "text") format = OutputFormat::text;
    else throw bad(fmt::format("unknown format '{}' (expected text or json)", value));
    return true;
  }
  return false;
}

// `--<name>` sets `value`, `--no-<name>` clears it.
static bool parse_on_off(std::string_view arg, std::string_view name, std::optional<bool>& value) {
  if (!arg.starts_with("--")) return false;
  arg.remove_prefix(2);
  const bool off = arg.starts_with("no-");
  if (off) arg.remove_prefix(3);
  if (arg != name) return false;
  value = !off;
  return true;
}

bool parse_lfs_option(std::string_view arg, std::optional<bool>& fetch) {
  return parse_on_off(arg, "lfs-fetch", fetch);
}

bool parse_cache_option(std::string_view arg, std::optional<bool>& cache) {
  return parse_on_off(arg, "cache", cache);
}

// The on/off options of the log: `--name` (or its short form) turns one on, `--no-name` off.
struct Switch {
  std::string_view name;        // without the leading "--"
  std::string_view short_name;  // "-q", or empty
  bool Command::*field;
};
constexpr Switch kSwitches[] = {
    {"reverse", "", &Command::reverse},
    {"full-history", "", &Command::full_history},
    {"first-parent", "", &Command::first_parent},
    {"graph", "", &Command::graph},
    {"follow", "", &Command::follow},
    {"quiet", "-q", &Command::quiet},
    {"verbose", "-v", &Command::verbose},
};

static bool parse_switch(std::string_view arg, Command& cmd) {
  for (const Switch& s : kSwitches) {
    if ((!s.short_name.empty() && arg == s.short_name) ||
        (arg.starts_with("--") && arg.substr(2) == s.name)) {
      cmd.*s.field = true;
      return true;
    }
    if (arg.starts_with("--no-") && arg.substr(5) == s.name) {
      cmd.*s.field = false;
      return true;
    }
  }
  return false;
}

// Reads a number option and checks that it lies in [lo, hi].
static double number_option(std::string_view name, std::string_view text, double lo, double hi) {
  double v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) || v < lo ||
      v > hi) {
    throw usage_error(fmt::format("option '{}' expects a number in [{}, {}], got '{}'", name, lo,
                                  hi, text));
  }
  return v;
}

static size_t count_option(std::string_view name, std::string_view text) {
  size_t v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    throw usage_error(fmt::format("option '{}' expects a non-negative integer, got '{}'", name,
                                  text));
  return v;
}

Command parse_command(const std::vector<std::string>& args) {
  Command cmd;
  bool no_index = false, after_dashdash = false, help = false, man = false, version = false;
  std::vector<std::string> positional, after;
  for (size_t i = 0; i < args.size(); ++i) {
    std::string_view a = args[i];
    if (after_dashdash) {
      after.emplace_back(a);
      continue;
    }
    if (a.empty() || a[0] != '-' || a == "-") {
      positional.emplace_back(a);
      continue;
    }
    // Options with a value are accepted as `--name=value` and as `--name value`.
    auto value_of = [&](std::string_view name) -> std::optional<std::string_view> {
      if (a.starts_with(name) && a.size() > name.size() && a[name.size()] == '=')
        return a.substr(name.size() + 1);
      if (a == name) {
        if (i + 1 >= args.size()) throw usage_error(fmt::format("option '{}' needs a value", name));
        return std::string_view(args[++i]);
      }
      return std::nullopt;
    };
    // Short options with a value: `-n 5`, `-n5`; and git's `-5` for `-n 5`.
    auto short_value = [&](char c) -> std::optional<std::string_view> {
      if (a.size() < 2 || a[1] != c) return std::nullopt;
      if (a.size() > 2) return a.substr(2);
      if (i + 1 >= args.size()) throw usage_error(fmt::format("switch '{}' needs a value", c));
      return std::string_view(args[++i]);
    };
    if (a == "--") {
      after_dashdash = true;
    } else if (a == "--no-index") {
      no_index = true;
    } else if (a == "-h") {
      help = true;
    } else if (a == "--help") {
      man = true;
    } else if (a == "--version") {
      version = true;
    } else if (a == "--compress") {
      cmd.compress = true;
    } else if (a == "--no-compress") {
      cmd.compress = false;
    } else if (parse_output_option(args, i, cmd.color, cmd.format)) {
      cmd.color_set = cmd.color_set || a.starts_with("--color") || a == "--no-color";
    } else if (parse_switch(a, cmd)) {
      // --reverse, --graph, -q ... or their --no- forms, already applied
    } else if (a == "--html" || a.starts_with("--html=")) {
      // `--html` alone is stdout; the file only as `--html=<file>`, since the word after a bare
      // `--html` is the model's path.
      cmd.html = a == "--html" ? "" : std::string(a.substr(7));
      if (a != "--html" && cmd.html->empty()) throw usage_error("--html= needs a file name");
    } else if (a == "--no-html") {
      cmd.html.reset();
    } else if (auto v = value_of("--png")) {
      if (v->empty()) throw usage_error("--png needs a folder");
      cmd.png_dir = *v;
    } else if (auto v = value_of("--up")) {
      // --up=y or --up=z: the axis the pictures stand the model on.
      if (*v != "y" && *v != "z")
        throw usage_error(fmt::format("--up expects y or z, got '{}'", *v));
      cmd.z_up = *v == "z";
    } else if (a == "--oneline") {
      cmd.view = LogView::oneline;
    } else if (a == "--stat") {
      cmd.view = LogView::stat;
    } else if (a == "--timeline") {
      cmd.view = LogView::timeline;
    } else if (a == "--no-pager") {
      cmd.pager = false;
    } else if (a == "--paginate") {
      cmd.pager = true;
    } else if (parse_lfs_option(a, cmd.lfs_fetch) || parse_cache_option(a, cmd.cache)) {
      // --lfs-fetch, --cache or their --no- forms, already applied
    } else if (auto v = value_of("--alpha")) {
      cmd.analysis.alpha = number_option("--alpha", *v, 0, 1);
      cmd.alpha_set = true;
    } else if (auto v = value_of("--sigma")) {
      cmd.analysis.sigma = number_option("--sigma", *v, 0, 1);
      cmd.sigma_set = true;
    } else if (auto v = value_of("--tolerance")) {
      cmd.analysis.tolerance = number_option("--tolerance", *v, 0, 1);
      cmd.tolerance_set = true;
    } else if (auto v = value_of("--max-count")) {
      cmd.max_count = count_option("--max-count", *v);
    } else if (auto v = value_of("--skip")) {
      cmd.skip = count_option("--skip", *v);
    } else if (auto v = value_of("--since")) {
      cmd.since = *v;
    } else if (auto v = value_of("--after")) {
      cmd.since = *v;
    } else if (auto v = value_of("--until")) {
      cmd.until = *v;
    } else if (auto v = value_of("--before")) {
      cmd.until = *v;
    } else if (auto v = value_of("--part")) {
      if (v->empty()) throw usage_error("--part needs a selector");
      cmd.part = *v;
    } else if (auto v = short_value('n')) {
      cmd.max_count = count_option("-n", *v);
    } else if (auto v = short_value('C')) {
      cmd.start_dir = *v;
    } else if (a.size() > 1 && a[0] == '-' && std::isdigit(static_cast<unsigned char>(a[1]))) {
      cmd.max_count = count_option("-<n>", a.substr(1));
    } else {
      throw usage_error(fmt::format("unknown option '{}'", a));
    }
  }
  if (help) {
    cmd.kind = Command::Kind::help;
    return cmd;
  }
  if (man) {
    cmd.kind = Command::Kind::man;
    return cmd;
  }
  if (version) {
    cmd.kind = Command::Kind::version;
    return cmd;
  }
  if (no_index) {
    cmd.files = positional;
    cmd.files.insert(cmd.files.end(), after.begin(), after.end());
    if (cmd.files.empty()) throw usage_error("--no-index needs at least one file");
    cmd.kind = Command::Kind::no_index;
    return cmd;
  }
  // `[<revision-range>] [--] <path>`: after `--` comes the path; without `--`, the last word is
  // the path and the words before it are revisions.
  if (after_dashdash) {
    if (after.size() != 1) {
      throw usage_error(after.empty() ? "no path given after '--'"
                                      : "give exactly one model path (history is per file)");
    }
    cmd.revisions = positional;
    cmd.path = after[0];
  } else {
    if (positional.empty()) throw usage_error("no model path given");
    cmd.path = positional.back();
    positional.pop_back();
    cmd.revisions = positional;
  }
  cmd.kind = Command::Kind::log;
  return cmd;
}

}  // namespace meshlog
