// run_check: `git meshlog check [<options>] <path> --part <selector> [--against <rev>]` — a
// `git bisect run` test: is one part of a known-good version still there, unchanged, in the
// version under test?
#pragma once

#include <span>

#include "cli/invocation.hpp"
#include "cli/read_args.hpp"

namespace meshlog {

// The text printed by `check -h` and after a check usage error.
extern const char* const kCheckUsage;
extern const std::span<const Option> kCheckOptions;  // for read_args and the completions

// Exit codes, as `git bisect run` reads them.
inline constexpr int kCheckGood = 0;    // every selected part is present and unchanged
inline constexpr int kCheckBad = 1;     // a selected part is missing or changed (one line each)
inline constexpr int kCheckSkip = 125;  // the version under test cannot be read: bisect skips it

// The words after "check" (invocation.args()). Prints the verdict on stdout; returns kCheckGood,
// kCheckBad or kCheckSkip. Throws FatalError (128 fatal: bad revision, unreadable known-good
// version, no such part; 129 usage) for errors that end the command — both make `git bisect run`
// stop. Reads the repository only (the tested version comes from a commit's tree, not the work
// tree).
int run_check(Invocation& invocation);

}  // namespace meshlog
