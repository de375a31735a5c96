#include "cli/run_setup.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>
#include <tuple>

#include "cli/command.hpp"
#include "git/libgit2.hpp"
#include "git/repository.hpp"
#include "util/errors.hpp"
#include "util/escape_text.hpp"

namespace meshlog {

namespace fs = std::filesystem;

const char* const kSetupUsage =
    "usage: git meshlog setup [--global]\n"
    "\n"
    "    --global   write to the user's git config (~/.gitconfig) and attributes file\n"
    "               (core.attributesFile, else ~/.config/git/attributes) instead of the\n"
    "               repository's .git/config and .git/info/attributes (--no-global)\n"
    "    -h         this help\n";

const std::vector<ConfigSetting>& mesh_config_settings() {
  static const std::vector<ConfigSetting> settings = {
      {"diff.mesh.textconv", "git-meshlog summary"},
      // The summary reads the whole model; caching it under refs/notes/textconv/mesh makes
      // `git log -p` over a long history cheap after the first run.
      {"diff.mesh.cachetextconv", "true"},
      // git substitutes $LOCAL and $REMOTE in the shell command; the quotes keep paths with
      // spaces in one word.
      {"difftool.meshlog.cmd", "git-meshlog diff \"$LOCAL\" \"$REMOTE\""},
      // The page goes to a folder of its own under $TMPDIR (git removes $LOCAL and $REMOTE
      // afterwards, the page stays); its path is printed, and $BROWSER or xdg-open opens it
      // where there is a desktop.
      {"difftool.meshlog-html.cmd",
       "d=$(mktemp -d -t meshlog-XXXXXX) && git-meshlog diff "
       "--html=\"$d/diff.html\" \"$LOCAL\" \"$REMOTE\" && { ${BROWSER:-xdg-open} \"$d/diff.html\" "
       ">/dev/null 2>&1 || true; }"},
  };
  return settings;
}

const std::vector<std::string>& mesh_attribute_lines() {
  // Attribute patterns are case-sensitive unless core.ignorecase, and exporters write both
  // spellings, so each extension is listed lower- and upper-case.
  static const std::vector<std::string> lines = [] {
    std::vector<std::string> out;
    for (const char* ext :
         {"obj", "stl", "ply", "off", "gltf", "glb", "fbx", "dae", "3mf", "3ds"}) {
      std::string lower = ext, upper = ext;
      for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
      out.push_back("*." + lower + " diff=mesh");
      out.push_back("*." + upper + " diff=mesh");
    }
    return out;
  }();
  return lines;
}

static constexpr Option kOptions[] = {flag_option("global", true), kShortHelpOption, kHelpOption};
const std::span<const Option> kSetupOptions = kOptions;

namespace {

struct Options {
  bool global = false;
};

Options parse_setup_args(const std::vector<std::string>& args, bool& help) {
  Options options;
  ArgReader reader(args, kSetupOptions);
  while (std::optional<Arg> a = reader.next()) {
    if (!a->option) throw usage_error(fmt::format("unexpected argument '{}'", a->operand));
    if (a->is("global")) {
      options.global = !a->negated;
    } else {
      help = true;  // -h or --help
    }
  }
  return options;
}

std::optional<std::string> non_empty_env(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == 0) return std::nullopt;
  return std::string(value);
}

std::string home_dir() {
  std::optional<std::string> home = non_empty_env("HOME");
  if (!home) throw fatal("$HOME is not set, so there is no global configuration to write");
  return *home;
}

// $XDG_CONFIG_HOME/git, or ~/.config/git when that is unset or empty (git's rule).
fs::path xdg_git_dir() {
  if (std::optional<std::string> xdg = non_empty_env("XDG_CONFIG_HOME"))
    return fs::path(*xdg) / "git";
  return fs::path(home_dir()) / ".config" / "git";
}

// The file `git config --global` writes: $GIT_CONFIG_GLOBAL when set; else ~/.gitconfig, except
// when only the XDG file exists (git's documented choice). An empty GIT_CONFIG_GLOBAL means
// "no global config" to git, which then refuses to write one.
fs::path global_config_path() {
  if (const char* forced = std::getenv("GIT_CONFIG_GLOBAL")) {
    if (*forced == 0)
      throw fatal("GIT_CONFIG_GLOBAL is empty, so there is no global config to write");
    return forced;
  }
  fs::path home = fs::path(home_dir()) / ".gitconfig";
  fs::path xdg = xdg_git_dir() / "config";
  std::error_code ec;
  if (!fs::exists(home, ec) && fs::exists(xdg, ec)) return xdg;
  return home;
}

// The global attributes file git reads: core.attributesFile from the system/global/XDG config
// (with ~ expanded), else $XDG_CONFIG_HOME/git/attributes or ~/.config/git/attributes.
fs::path global_attributes_path(const fs::path& global_config) {
  git_config* raw = nullptr;
  // The file we write wins over the defaults libgit2 finds (it may be $GIT_CONFIG_GLOBAL).
  check(git_config_open_default(&raw), "reading the git configuration");
  ConfigHandle config(raw);
  std::error_code ec;
  if (fs::exists(global_config, ec)) {
    check(git_config_add_file_ondisk(config.get(), global_config.c_str(), GIT_CONFIG_LEVEL_APP,
                                     nullptr, 1),
          "reading the git configuration");
  }
  git_buf buf = GIT_BUF_INIT;
  int rc = git_config_get_path(&buf, config.get(), "core.attributesfile");
  if (rc == GIT_ENOTFOUND) return xdg_git_dir() / "attributes";
  check(rc, "reading core.attributesFile");
  fs::path path(std::string(buf.ptr, buf.size));
  git_buf_dispose(&buf);
  return path;
}

// How a path is shown in the messages: relative to the current directory when under it
// (".git/config"), "~/…" under the home directory, absolute otherwise.
std::string display_path(const fs::path& path) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec).lexically_normal();
  std::string text = absolute.string();
  std::string cwd = fs::current_path(ec).string();
  if (!ec && !cwd.empty() && text.starts_with(cwd + "/")) return text.substr(cwd.size() + 1);
  if (std::optional<std::string> home = non_empty_env("HOME")) {
    std::string prefix = fs::path(*home).lexically_normal().string();
    if (!prefix.empty() && prefix.back() == '/') prefix.pop_back();
    if (text.starts_with(prefix + "/"))
      return (fs::path("~") / absolute.lexically_relative(prefix)).string();
  }
  return text;
}

int collect_value(const git_config_entry* entry, void* payload) {
  static_cast<std::vector<std::string>*>(payload)->push_back(entry->value);
  return 0;
}

// Writes the settings into the one config file at `path` (created when absent). Returns the
// lines to print, one per variable added or changed.
// Works on a copy at `staged`, so that the file itself changes only when run_setup renames the
// copy over it, after every check passed; messages name `path`.
std::vector<std::string> stage_config(const fs::path& path, const fs::path& staged) {
  std::error_code ec;
  std::string shown = display_path(path);
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw fatal(fmt::format("cannot write {}: not a regular file", shown));
  if (fs::exists(path, ec)) fs::copy_file(path, staged, fs::copy_options::overwrite_existing, ec);
  if (ec) throw fatal(fmt::format("cannot write {}: {}", shown, ec.message()));
  std::string what = "opening " + shown;
  git_config* raw = nullptr;
  check(git_config_open_ondisk(&raw, staged.c_str()), what.c_str());
  ConfigHandle config(raw);
  std::vector<std::string> printed;
  for (const ConfigSetting& setting : mesh_config_settings()) {
    std::vector<std::string> values;
    std::string reading = "reading " + setting.key + " in " + shown;
    int rc = git_config_get_multivar_foreach(config.get(), setting.key.c_str(), nullptr,
                                             collect_value, &values);
    if (rc != GIT_ENOTFOUND) check(rc, reading.c_str());
    if (values.size() == 1 && values[0] == setting.value) continue;
    std::string writing = "writing " + setting.key + " to " + shown;
    if (values.size() > 1) {
      // Several values for a single-valued variable: git itself would refuse to read it back,
      // so they are replaced by the one we write.
      check(git_config_delete_multivar(config.get(), setting.key.c_str(), ".*"), writing.c_str());
    }
    check(git_config_set_string(config.get(), setting.key.c_str(), setting.value.c_str()),
          writing.c_str());
    if (values.empty()) {
      printed.push_back(fmt::format("added to {}: {} = {}", shown, setting.key, setting.value));
    } else {
      std::string was;
      for (const std::string& v : values) was += (was.empty() ? "'" : ", '") + v + "'";
      printed.push_back(
          fmt::format("changed in {}: {} = {} (was {})", shown, setting.key, setting.value, was));
    }
  }
  return printed;
}

std::string trim(const std::string& line) {
  size_t begin = line.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  size_t end = line.find_last_not_of(" \t\r");
  return line.substr(begin, end - begin + 1);
}

// Writes the file at `path` with the attribute lines it misses appended to `staged`, when any is
// missing. A pattern the user already gave an attribute of their own (`*.obj -diff`) is left
// alone with a warning on stderr. Returns the lines to print, one per line added.
std::vector<std::string> stage_attributes(const fs::path& path, const fs::path& staged) {
  std::string shown = display_path(path);
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec)) {
    throw fatal(fmt::format("cannot write {}: not a regular file", shown));
  }
  std::string existing;
  if (fs::exists(path, ec)) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw fatal(fmt::format("cannot read {}", shown));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    existing = buffer.str();
  }
  std::set<std::string> present;
  std::map<std::string, std::string> by_pattern;  // the user's first line for each pattern
  std::istringstream lines(existing);
  for (std::string line; std::getline(lines, line);) {
    std::string t = trim(line);
    present.insert(t);
    std::string pattern = t.substr(0, t.find_first_of(" \t"));
    if (!t.empty() && t[0] != '#') by_pattern.emplace(pattern, t);
  }

  std::string append;
  std::vector<std::string> printed;
  for (const std::string& line : mesh_attribute_lines()) {
    if (present.count(line) != 0) continue;
    std::string pattern = line.substr(0, line.find(' '));
    if (auto own = by_pattern.find(pattern); own != by_pattern.end()) {
      // Appended after it, ours would silently override the user's choice.
      std::fprintf(stderr,
                   "warning: %s already has '%s'; left alone, so %s is not diffed in parts\n",
                   escape_text(shown).c_str(), escape_text(own->second).c_str(),
                   escape_text(pattern).c_str());
      continue;
    }
    append += line + "\n";
    printed.push_back(fmt::format("added to {}: {}", shown, line));
  }
  if (append.empty()) return printed;
  if (!existing.empty() && existing.back() != '\n') append = "\n" + append;
  std::ofstream out(staged, std::ios::binary | std::ios::trunc);
  out << existing << append;
  out.flush();
  if (!out) throw fatal(fmt::format("cannot write {}", shown));
  return printed;
}

// A file beside `path` to stage its new content in: the rename over `path` is then atomic.
fs::path staging_path(const fs::path& path) {
  return path.parent_path() / ("." + path.filename().string() + ".meshlog-setup");
}

// Creates the folder a file goes in (a user's ~/.config/git may not exist yet).
void create_folder_of(const fs::path& path) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec)
    throw fatal(
        fmt::format("cannot create {}: {}", display_path(path.parent_path()), ec.message()));
}

}  // namespace

int run_setup(Invocation& inv) {
  bool help = false;
  Options options = parse_setup_args(inv.args(), help);
  if (help) {
    std::fputs(kSetupUsage, stdout);
    return 0;
  }

  fs::path config_path, attributes_path;
  Libgit2Session session;
  if (options.global) {
    config_path = global_config_path();
    attributes_path = global_attributes_path(config_path);
  } else {
    // The common directory, so a linked worktree writes the main repository's files (git keeps
    // config and info/ there).
    fs::path common = git_repository_commondir(inv.repo().get());
    config_path = common / "config";
    attributes_path = common / "info" / "attributes";
  }

  // Both files are staged beside themselves first and renamed over only when both were staged:
  // a failure half way (an unwritable attributes folder) leaves the config untouched too.
  create_folder_of(config_path);
  create_folder_of(attributes_path);
  fs::path config_staged = staging_path(config_path);
  fs::path attributes_staged = staging_path(attributes_path);
  auto discard = [&] {
    std::error_code ec;
    fs::remove(config_staged, ec);
    fs::remove(attributes_staged, ec);
  };
  std::vector<std::string> printed, attributes;
  try {
    printed = stage_config(config_path, config_staged);
    attributes = stage_attributes(attributes_path, attributes_staged);
  } catch (...) {
    discard();
    throw;
  }
  for (const auto& [changed, staged, path] :
       {std::tuple{!printed.empty(), config_staged, config_path},
        std::tuple{!attributes.empty(), attributes_staged, attributes_path}}) {
    std::error_code ec;
    if (changed) fs::rename(staged, path, ec);
    if (ec) {
      discard();
      throw fatal(fmt::format("cannot write {}: {}", display_path(path), ec.message()));
    }
  }
  discard();
  printed.insert(printed.end(), attributes.begin(), attributes.end());
  if (printed.empty()) {
    std::printf("git-meshlog is already set up in %s and %s\n",
                escape_text(display_path(config_path)).c_str(),
                escape_text(display_path(attributes_path)).c_str());
  }
  for (const std::string& line : printed) std::printf("%s\n", escape_text(line).c_str());
  return 0;
}

}  // namespace meshlog
