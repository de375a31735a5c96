// run_no_index: `git meshlog --no-index <file>...` — files as keyframes, no repository.
#pragma once

#include "cli/command.hpp"
#include "cli/invocation.hpp"

namespace meshlog {

// Prints the log or JSON on stdout; returns the exit code.
int run_no_index(const Command& cmd, Invocation& invocation);

}  // namespace meshlog
