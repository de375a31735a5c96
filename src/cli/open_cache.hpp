// open_cache: the keyframe cache of a repository as the command line and git config ask for it.
#pragma once

#include <memory>
#include <optional>

#include "cache/keyframe_cache.hpp"
#include "cli/read_config.hpp"
#include "git/repository.hpp"

namespace meshlog {

// The cache under <git common dir>/meshlog/cache/, or null when `flag` (--cache / --no-cache),
// else meshlog.cache (a git boolean, default on) in `config` (read_config), turns it off.
// meshlog.cacheSize bounds it (a size as git spells it, default 512m). It only reads, and says nothing of it, where the
// repository is not ours to write: its git directory is read-only or belongs to another user.
// A bad config value is fatal: "bad config value 'x' for 'meshlog.cache': ...".
std::unique_ptr<KeyframeCache> open_keyframe_cache(const Repository& repo, const Config& config,
                                                   std::optional<bool> flag);

}  // namespace meshlog
