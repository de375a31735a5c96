// run_cache: `git meshlog cache --export [<revision>] [--] <path>` and `git meshlog cache
// --import` — the keyframe cache shared through git as notes on refs/notes/meshlog, so that a
// CI job computes a history once and everyone who fetches the notes runs warm.
#pragma once

#include <string>
#include <vector>

namespace meshlog {

extern const char* const kCacheUsage;
inline constexpr const char* kNotesRef = "refs/notes/meshlog";

// args: the words after "cache". Prints a summary on stderr; returns the exit code (0). Throws
// FatalError (128 fatal, 129 usage).
int run_cache(const std::vector<std::string>& args);

}  // namespace meshlog
