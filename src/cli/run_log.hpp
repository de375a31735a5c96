// run_log: `git meshlog [<options>] [<revision-range>] [--] <path>` — the part-level history of
// one model file, read from the object database (no checkout, nothing written); also -h, --help,
// --version and --no-index, which share the log's options.
#pragma once

#include "cli/invocation.hpp"

namespace meshlog {

// Prints the log (through the pager) or JSON on stdout; returns the exit code.
int run_log(Invocation& invocation);

}  // namespace meshlog
