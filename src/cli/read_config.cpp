#include "cli/read_config.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>

#include "cli/pager.hpp"
#include "cli/read_args.hpp"
#include "git/command_line_config.hpp"
#include "util/errors.hpp"

namespace meshlog {

OpenConfig open_config(const Repository* repo, const std::string& dir) {
  OpenConfig config;
  git_repository* found = nullptr;
  if (!repo && git_repository_open_ext(&found, dir.c_str(), 0, nullptr) < 0) found = nullptr;
  RepositoryHandle around(found);
  git_repository* r = repo ? repo->get() : found;
  git_config* raw = nullptr;
  int rc = r ? git_repository_config_snapshot(&raw, r) : git_config_open_default(&raw);
  config.handle.reset(rc < 0 ? nullptr : raw);
  return config;
}

std::optional<std::string> config_string(git_config* config, const char* name) {
  if (auto given = command_line_config(name)) return given;
  if (!config) return std::nullopt;
  git_buf buf = GIT_BUF_INIT;
  if (git_config_get_string_buf(&buf, config, name) < 0) return std::nullopt;
  std::string value(buf.ptr, buf.size);
  git_buf_dispose(&buf);
  return value;
}

Config read_config(const Repository* repo, const std::string& dir) {
  OpenConfig config = open_config(repo, dir);
  git_config* raw = config.get();
  Config c;
  c.alpha = config_string(raw, "meshlog.alpha");
  c.sigma = config_string(raw, "meshlog.sigma");
  c.tolerance = config_string(raw, "meshlog.tolerance");
  c.compress = config_string(raw, "meshlog.compress");
  c.max_size = config_string(raw, "meshlog.maxSize");
  c.lfs_fetch = config_string(raw, "meshlog.lfsFetch");
  c.cache = config_string(raw, "meshlog.cache");
  c.cache_size = config_string(raw, "meshlog.cacheSize");
  c.color_meshlog = config_string(raw, "color.meshlog");
  c.color_diff = config_string(raw, "color.diff");
  c.color_ui = config_string(raw, "color.ui");
  c.core_pager = config_string(raw, "core.pager");
  c.pager_meshlog = config_string(raw, "pager.meshlog");
  return c;
}

static double config_number(const std::string& name, const std::string& text, double lo,
                            double hi) {
  std::optional<double> v = parse_number(text);  // the spellings the command line takes
  if (!v || !(*v >= lo && *v <= hi))
    throw fatal(fmt::format("bad config value '{}' for '{}': expected a number in [{}, {}]", text,
                            name, lo, hi));
  return *v;
}

bool config_bool(const std::string& name, const std::string& text) {
  std::string v = text;
  for (char& ch : v) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  if (v == "true" || v == "yes" || v == "on") return true;
  if (v == "false" || v == "no" || v == "off" || v.empty()) return false;
  int64_t n = 0;
  auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  if (ec == std::errc() && end == v.data() + v.size()) return n != 0;
  throw fatal(fmt::format("bad boolean config value '{}' for '{}'", text, name));
}

bool lfs_fetch_wanted(const Config& c, std::optional<bool> flag) {
  if (flag) return *flag;
  return c.lfs_fetch && config_bool("meshlog.lfsFetch", *c.lfs_fetch);
}

std::string configured_pager(const Config& c, std::optional<bool> flag) {
  std::string program = c.core_pager.value_or("");
  bool page = true;
  if (c.pager_meshlog) {
    // A value that is not a boolean is the pager itself.
    try {
      page = config_bool("pager.meshlog", *c.pager_meshlog);
    } catch (const FatalError&) {
      program = *c.pager_meshlog;
    }
  }
  if (!flag.value_or(page)) return "";
  return choose_pager(program);
}

void apply_analysis_config(const Config& c, AnalysisOptions& options, bool alpha_set,
                           bool sigma_set, bool tolerance_set) {
  if (!alpha_set && c.alpha) options.alpha = config_number("meshlog.alpha", *c.alpha, 0, 1);
  if (!sigma_set && c.sigma) options.sigma = config_number("meshlog.sigma", *c.sigma, 0, 1);
  if (!tolerance_set && c.tolerance)
    options.tolerance = config_number("meshlog.tolerance", *c.tolerance, 0, 1);
}

// git's spellings: always, never, auto, and the booleans (true means auto since git 1.8.4).
static std::optional<ColorWhen> config_color(const std::optional<std::string>& value,
                                             const char* name) {
  if (!value) return std::nullopt;
  const std::string& v = *value;
  if (v == "always") return ColorWhen::always;
  if (v == "never") return ColorWhen::never;
  if (v == "auto") return ColorWhen::auto_;
  return config_bool(name, v) ? ColorWhen::auto_ : ColorWhen::never;
}

ColorWhen configured_color(const Config& c, bool diff, ColorWhen given, bool given_set) {
  const std::optional<ColorWhen> ui = config_color(c.color_ui, "color.ui");
  const std::optional<ColorWhen> own = diff ? config_color(c.color_diff, "color.diff")
                                            : config_color(c.color_meshlog, "color.meshlog");
  if (given_set) return given;
  return own ? *own : ui ? *ui : given;
}

void apply_config(Command& cmd, const Config& c) {
  apply_analysis_config(c, cmd.analysis, cmd.alpha_set, cmd.sigma_set, cmd.tolerance_set);
  if (!cmd.compress && c.compress) cmd.compress = config_bool("meshlog.compress", *c.compress);
  cmd.color = configured_color(c, false, cmd.color, cmd.color_set);
}

}  // namespace meshlog
