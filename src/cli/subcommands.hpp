// subcommands: the one list of git-meshlog's subcommands. main dispatches from it, the log's typo
// hint and the usage text name its entries, and the tests hold the shell completions to it.
#pragma once

#include <span>
#include <string_view>

#include "cli/invocation.hpp"
#include "cli/read_args.hpp"

namespace meshlog {

struct Subcommand {
  std::string_view name;     // the word after `git meshlog`; "" for the log itself
  std::string_view summary;  // one line, as the zsh completion describes it
  int (*run)(Invocation&);   // returns the exit code; throws FatalError
  std::span<const Option> options;
  const char* usage;  // printed by -h, and after a usage error
};

// The log first, then the subcommands in the order the usage lists them.
std::span<const Subcommand> subcommands();

// The subcommand that `args[0]` names, or the log for anything else (a model file named like a
// subcommand is reached with `git meshlog -- diff`).
const Subcommand& find_subcommand(const std::vector<std::string>& args);

// The subcommand spelled nearly like `word` (at most two edits), for "did you mean"; null when
// none is.
const Subcommand* nearest_subcommand(std::string_view word);

}  // namespace meshlog
