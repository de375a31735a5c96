#include "cli/pager.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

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
  if (pipe(fds) != 0) return;
  std::fflush(stdout);
  pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return;
  }
  if (pid == 0) {
    dup2(fds[0], STDIN_FILENO);
    close(fds[0]);
    close(fds[1]);
    setenv("LESS", "FRX", 0);
    setenv("LV", "-c", 0);
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[0]);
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
  dup2(saved_stdout_, STDOUT_FILENO);
  close(saved_stdout_);
  int status = 0;
  waitpid(pid_, &status, 0);
}

}  // namespace meshlog
