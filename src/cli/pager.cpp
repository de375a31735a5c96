#include "cli/pager.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "util/run_child.hpp"

namespace meshlog {

std::string choose_pager(const std::string& core_pager) {
  if (const char* p = std::getenv("GIT_PAGER")) return p;
  if (!core_pager.empty()) return core_pager;
  if (const char* p = std::getenv("PAGER")) return p;
  return "less";
}

Pager::Pager(const std::string& command) {
  if (command.empty() || command == "cat" || !isatty(STDOUT_FILENO)) return;
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return;
  std::fflush(stdout);
  ChildOptions pager;
  pager.argv = {"/bin/sh", "-c", command};
  pager.input_fd = fds[0];
  for (const char* setting : {"LESS=FRX", "LV=-c"}) {
    std::string entry = setting;
    if (!std::getenv(entry.substr(0, entry.find('=')).c_str())) pager.env.push_back(entry);
  }
  pid_t pid = start_child(pager);
  close(fds[0]);
  if (pid < 0) {
    close(fds[1]);
    return;
  }
  saved_stdout_ = dup(STDOUT_FILENO);
  dup2(fds[1], STDOUT_FILENO);
  close(fds[1]);
  // A user quitting the pager early must not kill us with SIGPIPE mid-write; writes then fail
  // quietly.
  signal(SIGPIPE, SIG_IGN);
  pid_ = pid;
}

Pager::~Pager() {
  if (pid_ <= 0) return;
  std::fflush(stdout);
  dup2(saved_stdout_, STDOUT_FILENO);  // the pager reads to the end of its input and quits
  close(saved_stdout_);
  wait_child(pid_);
}

}  // namespace meshlog
