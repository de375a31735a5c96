// read_config: the git config every subcommand reads, from one place: `git -c key=value`
// (GIT_CONFIG_PARAMETERS, as git hands it on) first, then the config files, each value checked
// the same way whichever it came from.
//
// Choices: the log, --no-index and blame take their colour from color.meshlog, then color.ui;
// diff from color.diff, then color.ui, as git's own diff does. A colour value that git would not
// take (not always, never, auto or a boolean) is fatal, as a bad meshlog.* value is. Only the log
// pages (core.pager, pager.meshlog); diff runs inside git's own diff and blame's output is short.
#pragma once

#include <optional>
#include <string>

#include "analysis/options.hpp"
#include "cli/command.hpp"
#include "git/libgit2.hpp"
#include "git/repository.hpp"

namespace meshlog {

struct Config {
  std::optional<std::string> alpha, sigma, tolerance, compress;  // meshlog.*
  std::optional<std::string> color_meshlog, color_diff, color_ui, core_pager, pager_meshlog;
};

// A config with the libgit2 session it is read in: libgit2 has to stay initialised while the
// config is used (a lookup after git_libgit2_shutdown leaks its error state, and is not allowed).
struct OpenConfig {
  Libgit2Session session;  // declared first: freed after the handle
  ConfigHandle handle;
  git_config* get() const { return handle.get(); }
};

// The config of `repo`; with `repo` null, of the repository around the current directory (git
// runs a textconv and an external diff there), else the user's and the system's. A null handle
// when no config can be opened.
OpenConfig open_config(const Repository* repo);

// `git -c name=value` first, as git reads it, then `config` (may be null).
std::optional<std::string> config_string(git_config* config, const char* name);

Config read_config(const Repository* repo);

// meshlog.alpha, .sigma, .tolerance into `options`, each unless `*_set` says the command line
// gave it. A bad value throws FatalError: "bad config value '5' for 'meshlog.alpha': …".
void apply_analysis_config(const Config& c, AnalysisOptions& options, bool alpha_set = false,
                           bool sigma_set = false, bool tolerance_set = false);

// The colour a command's own key (color.meshlog, or color.diff for diff), then color.ui, ask
// for; `given` when the command line set the colour (both keys are still checked, as git checks
// every key it reads). A bad value throws FatalError.
ColorWhen configured_color(const Config& c, bool diff, ColorWhen given, bool given_set);

// The log's and --no-index's settings: analysis, meshlog.compress and the colour, where the
// command line left them unset.
void apply_config(Command& cmd, const Config& c);

}  // namespace meshlog
