// run_cache: `git meshlog cache --export [<revision>] [--] <path>` and `git meshlog cache
// --import` — the keyframe cache shared through git as notes on refs/notes/meshlog, so that a
// CI job computes a history once and everyone who fetches the notes runs warm.
#pragma once

#include <span>

#include "cli/invocation.hpp"
#include "cli/read_args.hpp"

namespace meshlog {

extern const char* const kCacheUsage;
extern const std::span<const Option> kCacheOptions;  // for read_args and the completions
inline constexpr const char* kNotesRef = "refs/notes/meshlog";

// The words after "cache" (invocation.args()). Prints a summary on stderr; returns the exit code
// (0). Throws FatalError (128 fatal, 129 usage).
int run_cache(Invocation& invocation);

}  // namespace meshlog
