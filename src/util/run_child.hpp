// run_child: one program run to completion, for the helpers git-meshlog calls (git lfs fetch,
// git fetch of a partial clone's missing objects).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace meshlog {

// Runs argv (looked up in PATH, no shell) with `input` on its stdin (nothing: /dev/null), its
// stdout sent to our stderr (our stdout is the command's output) and its stderr left as ours,
// and GIT_TERMINAL_PROMPT=0 so that it cannot wait for a user. A child that stops reading its
// input early does not kill us with SIGPIPE. Returns its exit status; -1 when it could not be
// started, was killed at the deadline (timeout_ms) or died of a signal.
int run_child(const std::vector<std::string>& argv, int timeout_ms, const std::string& input = {});

// Runs argv like run_child, stdin from /dev/null, and returns what it wrote to stdout; nullopt
// when it could not be started, exited with a non-zero status, died or passed the deadline.
std::optional<std::string> run_child_output(const std::vector<std::string>& argv, int timeout_ms);

}  // namespace meshlog
