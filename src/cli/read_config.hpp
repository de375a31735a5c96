// read_config: the git config every subcommand reads, from one place: `git -c key=value`
// (GIT_CONFIG_PARAMETERS, as git hands it on) first, then the config files, each value checked
// the same way whichever it came from.
//
// Choices: the log, --no-index and blame take their colour from color.meshlog, then color.ui;
// diff from color.diff, then color.ui, as git's own diff does. A colour value that git would not
// take (not always, never, auto or a boolean) is fatal, as a bad meshlog.* value is. The log,
// diff and blame page (core.pager, pager.meshlog) when their text goes to a terminal.
#pragma once

#include <optional>
#include <string>

#include "analysis/options.hpp"
#include "cli/command.hpp"
#include "git/libgit2.hpp"
#include "git/repository.hpp"

namespace meshlog {

struct Config {
  std::optional<std::string> alpha, sigma, tolerance, compress, max_size, lfs_fetch;  // meshlog.*
  std::optional<std::string> cache, cache_size;  // meshlog.cache, meshlog.cacheSize (open_cache)
  std::optional<std::string> color_meshlog, color_diff, color_ui, core_pager, pager_meshlog;
};

// A config with the libgit2 session it is read in: libgit2 has to stay initialised while the
// config is used (a lookup after git_libgit2_shutdown leaks its error state, and is not allowed).
struct OpenConfig {
  Libgit2Session session;  // declared first: freed after the handle
  ConfigHandle handle;
  git_config* get() const { return handle.get(); }
};

// The config of `repo`; with `repo` null, of the repository around `dir` (git runs a textconv
// and an external diff there), else the user's and the system's. A null handle when no config
// can be opened.
OpenConfig open_config(const Repository* repo, const std::string& dir = ".");

// `git -c name=value` first, as git reads it, then `config` (may be null).
std::optional<std::string> config_string(git_config* config, const char* name);

Config read_config(const Repository* repo, const std::string& dir = ".");

// meshlog.alpha, .sigma, .tolerance into `options`, each unless `*_set` says the command line
// gave it. A bad value throws FatalError: "bad config value '5' for 'meshlog.alpha': …".
void apply_analysis_config(const Config& c, AnalysisOptions& options, bool alpha_set = false,
                           bool sigma_set = false, bool tolerance_set = false);

// The colour a command's own key (color.meshlog, or color.diff for diff), then color.ui, ask
// for; `given` when the command line set the colour (both keys are still checked, as git checks
// every key it reads). A bad value throws FatalError.
ColorWhen configured_color(const Config& c, bool diff, ColorWhen given, bool given_set);

// A git boolean ("true", "yes", "on", a non-zero integer, or the empty value "false"...), any
// case; anything else throws FatalError: "bad boolean config value 'x' for 'meshlog.compress'".
bool config_bool(const std::string& name, const std::string& text);

// meshlog.lfsFetch unless the command line said (--lfs-fetch / --no-lfs-fetch); default no.
bool lfs_fetch_wanted(const Config& c, std::optional<bool> flag);

// The pager command for text output (choose_pager), or "" for none: --paginate / --no-pager
// (`flag`) first, then pager.meshlog (a boolean turns paging on or off, any other value is the
// pager to run), then core.pager.
std::string configured_pager(const Config& c, std::optional<bool> flag);

// The log's and --no-index's settings: analysis, meshlog.compress and the colour, where the
// command line left them unset.
void apply_config(Command& cmd, const Config& c);

}  // namespace meshlog
