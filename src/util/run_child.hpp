// run_child: the one way git-meshlog, its tests and its benchmarks start another program — the
// helpers it calls (git lfs fetch, git fetch of a partial clone's missing objects, git log
// --graph, man), the pager, and the real binary under test or under the clock.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace meshlog {

// Where one of the child's output streams goes.
enum class ChildOutput {
  inherit,    // ours
  to_stderr,  // our stderr (for stdout: our stdout is the command's own output)
  capture,    // read into ChildResult::out or ::err, up to max_capture bytes
  discard,    // /dev/null
};

struct ChildOptions {
  std::vector<std::string> argv;  // argv[0] is looked up on PATH; no shell
  std::string cwd;                // empty: ours
  std::vector<std::string> env;   // our environment, with NAME=VALUE added (or replacing NAME)
                                  // and a bare NAME removed
  // stdin: `input` written to a pipe (run_child only), else `input_fd` (start_child: a pipe's
  // read end the caller writes to), else the file `input_file`, else /dev/null.
  std::string input;
  int input_fd = -1;
  std::string input_file;
  ChildOutput out = ChildOutput::inherit;
  ChildOutput err = ChildOutput::inherit;
  int timeout_ms = 0;  // past it the child is killed (SIGKILL); 0: no deadline
  // Bytes kept of each captured stream; the rest is read and dropped (so the child never blocks
  // on a full pipe) and ChildResult::truncated is set.
  size_t max_capture = SIZE_MAX;
};

struct ChildResult {
  bool started = false;    // false: the program could not be started (not found, bad cwd)
  int exit_code = -1;      // its exit status when it exited, else -1
  int signal = 0;          // the signal it died of (SIGKILL at the deadline), else 0
  bool timed_out = false;  // killed at the deadline
  bool truncated = false;  // a captured stream passed max_capture
  std::string out, err;    // captured streams
  double wall_ms = 0;      // start to reap
  double cpu_ms = 0;       // the child's user + system time (and its own waited-for children)
  long max_rss_kib = 0;    // its peak resident memory, as wait4(2) reports it
  bool ok() const { return exit_code == 0; }
};

// Runs the child to completion: feeds `input`, drains the captured streams together (neither side
// can block the other on a full pipe) until the child ends or the deadline passes. Writing to a
// child that stopped reading never raises SIGPIPE in us (SIGPIPE is ignored while we write, EPIPE
// ends the input). Never throws for the child's sake: a failed start is `started == false`.
ChildResult run_child(const ChildOptions& options);

// Starts the child and returns at once (a long-lived child such as the pager): its pid, or -1
// when it could not be started. Takes neither `input` nor captured streams.
pid_t start_child(const ChildOptions& options);

// Waits for a child from start_child to end (killing it at the deadline when timeout_ms > 0).
ChildResult wait_child(pid_t pid, int timeout_ms = 0);

// The helpers git-meshlog calls: argv with `input` on stdin (nothing: /dev/null), its stdout sent
// to our stderr and its stderr left as ours, GIT_TERMINAL_PROMPT=0 so that it cannot wait for a
// user, and a deadline. Returns its exit status; -1 when it could not be started, was killed at
// the deadline or died of a signal.
int run_helper(const std::vector<std::string>& argv, int timeout_ms, const std::string& input = {});

// Runs argv like run_helper, stdin from /dev/null, and returns what it wrote to stdout; nullopt
// when it could not be started, exited with a non-zero status, died, passed the deadline or
// wrote more than max_bytes.
std::optional<std::string> run_helper_output(const std::vector<std::string>& argv, int timeout_ms,
                                             size_t max_bytes = size_t(256) << 20);

}  // namespace meshlog
