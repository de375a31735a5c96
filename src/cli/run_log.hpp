// run_log: `git meshlog [<options>] [<revision-range>] [--] <path>` — the part-level history of
// one model file, read from the object database (no checkout, nothing written).
#pragma once

#include "cli/command.hpp"

namespace meshlog {

int run_log(Command cmd);

}  // namespace meshlog
