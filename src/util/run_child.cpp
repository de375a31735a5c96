#include "util/run_child.hpp"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

extern char** environ;

namespace meshlog {

namespace {

int64_t now_ms() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return int64_t(ts.tv_sec) * 1000 + ts.tv_nsec / 1000000;
}

// Writes all of `text` to fd, giving up when the reader is gone: SIGPIPE is ignored around the
// writes (a child that exits early must not end us), EPIPE ends them.
void write_all(int fd, const std::string& text) {
  struct sigaction ignore = {}, old = {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &old);
  for (size_t done = 0; done < text.size();) {
    ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += size_t(n);
  }
  sigaction(SIGPIPE, &old, nullptr);
}

// Reads fd to its end into `output`, until the deadline at the latest.
void read_all(int fd, std::string& output, int64_t deadline) {
  char buffer[65536];
  for (;;) {
    pollfd ready = {fd, POLLIN, 0};
    int64_t left = deadline - now_ms();
    if (left <= 0) return;
    int polled = poll(&ready, 1, int(std::min<int64_t>(left, 1000)));
    if (polled < 0 && errno != EINTR) return;
    if (polled <= 0) continue;
    ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    output.append(buffer, size_t(n));
  }
}

// run_child, and with `output` the child's stdout is read into it instead of going to stderr.
int spawn_and_wait(const std::vector<std::string>& argv, int timeout_ms, const std::string& input,
                   std::string* output) {
  int pipe_fds[2] = {-1, -1};
  int out_fds[2] = {-1, -1};
  if (!input.empty() && pipe2(pipe_fds, O_CLOEXEC) != 0) return -1;
  if (output != nullptr && pipe2(out_fds, O_CLOEXEC) != 0) {
    if (!input.empty()) close(pipe_fds[0]), close(pipe_fds[1]);
    return -1;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (input.empty()) {
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  } else {
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], 0);  // dup2 clears O_CLOEXEC
  }
  posix_spawn_file_actions_adddup2(&actions, output != nullptr ? out_fds[1] : 2, 1);

  std::vector<std::string> env_strings;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e)
    if (std::strncmp(*e, "GIT_TERMINAL_PROMPT=", 20) != 0) env_strings.emplace_back(*e);
  env_strings.emplace_back("GIT_TERMINAL_PROMPT=0");
  std::vector<char*> envp;
  for (std::string& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<std::string> args = argv;
  std::vector<char*> argp;
  for (std::string& s : args) argp.push_back(s.data());
  argp.push_back(nullptr);

  pid_t pid = -1;
  int spawned = posix_spawnp(&pid, argp[0], &actions, nullptr, argp.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (!input.empty()) {
    close(pipe_fds[0]);
    if (spawned == 0) write_all(pipe_fds[1], input);
    close(pipe_fds[1]);
  }
  const int64_t deadline = now_ms() + timeout_ms;
  if (output != nullptr) {
    close(out_fds[1]);
    if (spawned == 0) read_all(out_fds[0], *output, deadline);
    close(out_fds[0]);
  }
  if (spawned != 0) return -1;

  int status = 0;
  for (;;) {
    pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (done < 0 && errno != EINTR) return -1;
    if (now_ms() >= deadline) break;
    timespec pause = {0, 20 * 1000 * 1000};
    nanosleep(&pause, nullptr);
  }
  kill(pid, SIGKILL);
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return -1;
}

}  // namespace

int run_child(const std::vector<std::string>& argv, int timeout_ms, const std::string& input) {
  return spawn_and_wait(argv, timeout_ms, input, nullptr);
}

std::optional<std::string> run_child_output(const std::vector<std::string>& argv, int timeout_ms) {
  std::string output;
  if (spawn_and_wait(argv, timeout_ms, {}, &output) != 0) return std::nullopt;
  return output;
}

}  // namespace meshlog
