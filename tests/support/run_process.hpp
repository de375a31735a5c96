// run_process: runs a program (no shell) and captures its exit code, stdout and stderr — for
// end-to-end tests of the real binary. A thin layer over run_child, which git-meshlog uses too.
#pragma once

#include <string>
#include <vector>

namespace meshlog::test {

struct ProcessResult {
  int exit_code = -1;  // the program's exit status; 128 + signal when killed by one
  std::string out;
  std::string err;
};

// argv[0] is looked up on PATH. `cwd` empty = the current directory. `env` entries NAME=VALUE are
// added to (or override) the inherited environment; a bare NAME removes it. `input` goes to
// stdin. A program that cannot be started exits 127, as in a shell.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& cwd = {},
                          const std::vector<std::string>& env = {},
                          const std::string& input = {});

}  // namespace meshlog::test
