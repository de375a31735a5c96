// run_blame: `git meshlog blame [<options>] <path> [<rev>]` — for every part of the file at
// <rev> (default HEAD), the commit that added it and the commit that last changed it.
#pragma once

#include <string>
#include <vector>

#include "analysis/options.hpp"
#include "git/repository.hpp"
#include "git/walk_history.hpp"
#include "render/report.hpp"

namespace meshlog {

// The text printed by `blame -h` and after a blame usage error.
extern const char* const kBlameUsage;

// args: the words after "blame". Prints on stdout; returns the exit code (0). Throws FatalError
// (128 fatal, 129 usage) for errors that end the command.
int run_blame(const std::vector<std::string>& args);

}  // namespace meshlog
