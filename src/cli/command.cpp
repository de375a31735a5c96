#include "cli/command.hpp"

#include <fmt/format.h>
#include <unistd.h>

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
    "    --no-pager            do not pipe the output into a pager (--paginate: do)\n"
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

bool read_output_option(const Arg& a, OutputFormat& format, ColorWhen& color, bool& color_set) {
  if (a.is("color")) {
    std::string_view when = a.value.value_or("always");
    if (a.negated || when == "never") {
      color = ColorWhen::never;
    } else if (when == "always") {
      color = ColorWhen::always;
    } else if (when == "auto") {
      color = ColorWhen::auto_;
    } else {
      throw usage_error(fmt::format("invalid --color value '{}' (always, never or auto)", when));
    }
    color_set = true;
    return true;
  }
  if (a.is("format")) {
    if (*a.value == "json") {
      format = OutputFormat::json;
    } else if (*a.value == "text") {
      format = OutputFormat::text;
    } else {
      throw usage_error(fmt::format("unknown format '{}' (expected text or json)", *a.value));
    }
    return true;
  }
  return false;
}

bool read_pager_option(const Arg& a, std::optional<bool>& pager) {
  if (!a.is("no-pager") && !a.is("paginate")) return false;
  pager = a.is("paginate");
  return true;
}

bool read_html_option(const Arg& a, std::optional<std::string>& html) {
  if (!a.is("html")) return false;
  if (a.negated) {
    html.reset();
  } else {
    if (a.value && a.value->empty()) throw usage_error("--html= needs a file name");
    html = std::string(a.value.value_or(""));
  }
  return true;
}

namespace {

// The on/off options of the log: `--name` (or its short form) turns one on, `--no-name` off.
struct Switch {
  std::string_view name;
  bool Command::*field;
};
constexpr Switch kSwitches[] = {
    {"reverse", &Command::reverse},
    {"full-history", &Command::full_history},
    {"first-parent", &Command::first_parent},
    {"graph", &Command::graph},
    {"follow", &Command::follow},
    {"quiet", &Command::quiet},
    {"verbose", &Command::verbose},
};

constexpr Option kOptions[] = {
    value_option("max-count", 'n', true),
    value_option("skip"),
    value_option("since"),
    value_option("after"),
    value_option("until"),
    value_option("before"),
    flag_option("reverse", true),
    flag_option("full-history", true),
    flag_option("first-parent", true),
    flag_option("graph", true),
    flag_option("follow", true),
    flag_option("oneline"),
    flag_option("stat"),
    flag_option("timeline"),
    value_option("part"),
    flag_option("no-index"),
    kFormatOption,
    optional_value_option("html", true),
    value_option("png"),
    value_option("up"),
    flag_option("compress", true),
    kColorOption,
    kNoPagerOption,
    kPaginateOption,
    flag_option("quiet", true, 'q'),
    flag_option("verbose", true, 'v'),
    kLfsFetchOption,
    kCacheOption,
    value_option("alpha"),
    value_option("sigma"),
    value_option("tolerance"),
    short_option('C', Option::Value::required),
    kShortHelpOption,
    kHelpOption,
    flag_option("version"),
};

}  // namespace

const std::span<const Option> kLogOptions = kOptions;

Command parse_command(const std::vector<std::string>& args) {
  Command cmd;
  bool no_index = false, help = false, man = false, version = false;
  std::vector<std::string> positional, after;
  ArgReader reader(args, kLogOptions);
  while (std::optional<Arg> a = reader.next()) {
    if (!a->option) {
      (a->after_dashdash ? after : positional).emplace_back(a->operand);
      continue;
    }
    auto on = [&](std::string_view name) {
      for (const Switch& s : kSwitches)
        if (s.name == name) cmd.*s.field = !a->negated;
    };
    if (a->is("no-index")) {
      no_index = true;
    } else if (a->is("h")) {
      help = true;
    } else if (a->is("help")) {
      man = true;
    } else if (a->is("version")) {
      version = true;
    } else if (a->is("compress")) {
      cmd.compress = !a->negated;
    } else if (read_output_option(*a, cmd.format, cmd.color, cmd.color_set)) {
      // --format, --color or --no-color, already applied
    } else if (read_pager_option(*a, cmd.pager)) {
      // --no-pager or --paginate, already applied
    } else if (read_html_option(*a, cmd.html)) {
      // `--html` alone is stdout; the file only as `--html=<file>`, since the word after a bare
      // `--html` is the model's path.
    } else if (a->is("png")) {
      if (a->value->empty()) throw usage_error("--png needs a folder");
      cmd.png_dir = *a->value;
    } else if (a->is("up")) {
      // --up=y or --up=z: the axis the pictures stand the model on.
      if (*a->value != "y" && *a->value != "z")
        throw usage_error(fmt::format("--up expects y or z, got '{}'", *a->value));
      cmd.z_up = *a->value == "z";
    } else if (a->is("oneline")) {
      cmd.view = LogView::oneline;
    } else if (a->is("stat")) {
      cmd.view = LogView::stat;
    } else if (a->is("timeline")) {
      cmd.view = LogView::timeline;
    } else if (a->is("lfs-fetch")) {
      cmd.lfs_fetch = !a->negated;
    } else if (a->is("cache")) {
      cmd.cache = !a->negated;
    } else if (a->is("alpha")) {
      cmd.analysis.alpha = a->number(0, 1);
      cmd.alpha_set = true;
    } else if (a->is("sigma")) {
      cmd.analysis.sigma = a->number(0, 1);
      cmd.sigma_set = true;
    } else if (a->is("tolerance")) {
      cmd.analysis.tolerance = a->number(0, 1);
      cmd.tolerance_set = true;
    } else if (a->is("max-count")) {
      cmd.max_count = a->count();
    } else if (a->is("skip")) {
      cmd.skip = a->count();
    } else if (a->is("since") || a->is("after")) {
      cmd.since = *a->value;
    } else if (a->is("until") || a->is("before")) {
      cmd.until = *a->value;
    } else if (a->is("part")) {
      cmd.part = a->text();
    } else if (a->is("C")) {
      cmd.start_dir = *a->value;
    } else {
      on(a->option->name);  // --reverse, --graph, -q ... or their --no- forms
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
  if (reader.saw_dashdash()) {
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
