// Invocation: what every subcommand starts from, built once by main — the words after the
// subcommand's name, the working directory, the environment git consults, the repository
// (opened on first use), its git config, and the colour and pager choices made from them.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/configured_read_limits.hpp"
#include "cli/open_cache.hpp"
#include "cli/pager.hpp"
#include "cli/read_config.hpp"
#include "git/repository.hpp"
#include "io/load_mesh.hpp"

namespace meshlog {

class Invocation {
 public:
  // `args`: the words after the subcommand's name (after the program's name for the log).
  // Reads GIT_DIR and its kin; opens nothing yet.
  explicit Invocation(std::vector<std::string> args);

  const std::vector<std::string>& args() const { return args_; }
  // The directory the command runs in: -C's when given (as typed), else the current one (read
  // on first use: "fatal: cannot read the current directory" when it is gone).
  const std::string& dir();
  // -C <dir>: run as if started there. Only before the repository or the config is read.
  void change_dir(const std::string& dir);

  // The repository around dir() (GIT_DIR honoured), opened on the first call. Throws FatalError
  // "fatal: not a git repository ..." outside one.
  Repository& repo();
  bool has_repo() const { return repo_.has_value(); }

  // git config (`git -c` first, then the files), read on the first call: the repository's when
  // it is open by then, else that of the repository around dir(), else the user's and the
  // system's. Commands that need a repository open it before they read the config.
  const Config& config();
  ReadLimits read_limits() { return configured_read_limits(config()); }  // meshlog.maxSize
  bool lfs_fetch(std::optional<bool> flag) { return lfs_fetch_wanted(config(), flag); }
  // The keyframe cache of repo(), or null when --cache / --no-cache (`flag`), else meshlog.cache,
  // turns it off (open_keyframe_cache; meshlog.cacheSize bounds it).
  std::unique_ptr<KeyframeCache> cache(std::optional<bool> flag) {
    return open_keyframe_cache(repo(), config(), flag);
  }
  // Whether to colour stdout: the command line's choice when `given_set`, else `key`'s config
  // (color.meshlog, or color.diff for diff), then color.ui; then NO_COLOR, TERM and the terminal.
  enum class ColorKey { meshlog, diff };
  bool color(ColorWhen given, bool given_set, ColorKey key = ColorKey::meshlog);
  // Sends the rest of stdout through the pager, as the log does (configured_pager; only when
  // stdout is a terminal), until the returned object goes.
  std::unique_ptr<Pager> page(std::optional<bool> flag);

 private:
  std::vector<std::string> args_;
  std::string cwd_, start_dir_;
  GitEnvironment env_;
  std::optional<Repository> repo_;
  std::optional<Config> config_;
};

}  // namespace meshlog
