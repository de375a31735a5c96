// run_blame: `git meshlog blame [<options>] <path> [<rev>]` — for every part of the file at
// <rev> (default HEAD), the commit that added it and the commit that last changed it.
#pragma once

#include <span>

#include "cli/invocation.hpp"
#include "cli/read_args.hpp"

namespace meshlog {

// The text printed by `blame -h` and after a blame usage error.
extern const char* const kBlameUsage;
extern const std::span<const Option> kBlameOptions;  // for read_args and the completions

// The words after "blame" (invocation.args()). Prints on stdout, the text through the pager as
// the log does; returns the exit code (0). Throws FatalError (128 fatal, 129 usage) for errors
// that end the command.
int run_blame(Invocation& invocation);

}  // namespace meshlog
