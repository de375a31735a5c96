// run_setup: `git meshlog setup [--global]` — writes the git integration (the textconv driver,
// the difftool and the `diff=mesh` attributes for model files) into the repository's or the
// user's configuration, only when asked to, printing every line it adds. Idempotent.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "cli/invocation.hpp"
#include "cli/read_args.hpp"

namespace meshlog {

// The usage text of `git meshlog setup`, ending in a newline.
extern const char* const kSetupUsage;

// One configuration variable, as `git config <key> <value>` takes it (value unquoted).
struct ConfigSetting {
  std::string key;
  std::string value;
};

// The settings setup writes, in order. The single source of truth: git-integration/gitconfig
// must list the same (a test checks it).
const std::vector<ConfigSetting>& mesh_config_settings();

// The attribute lines setup appends, in order ("*.obj diff=mesh", "*.OBJ diff=mesh", …).
// git-integration/gitattributes must list the same, comments and blank lines aside.
const std::vector<std::string>& mesh_attribute_lines();

extern const std::span<const Option> kSetupOptions;  // for read_args and the completions

// The words after "setup" (invocation.args()). Prints on stdout; returns the exit code. Throws
// FatalError (128 fatal, 129 usage) for errors that end the command.
int run_setup(Invocation& invocation);

}  // namespace meshlog
