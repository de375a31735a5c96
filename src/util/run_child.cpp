#include "util/run_child.hpp"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

extern char** environ;

namespace meshlog {

namespace {

double now_ms() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) / 1e6;
}

// Our environment with `extra` applied in order: NAME=VALUE replaces or adds NAME, a bare NAME
// removes it; each name is left once.
std::vector<std::string> child_environment(const std::vector<std::string>& extra) {
  auto name_of = [](std::string_view entry) { return entry.substr(0, entry.find('=')); };
  std::vector<std::string> env;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) env.emplace_back(*e);
  for (const std::string& x : extra) {
    std::erase_if(env, [&](const std::string& e) { return name_of(e) == name_of(x); });
    if (x.find('=') != std::string::npos) env.push_back(x);
  }
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

void close_fd(int& fd) {
  if (fd >= 0) close(fd);
  fd = -1;
}

// The pipes of one run: [0] read end, [1] write end; -1 when not used.
struct Pipes {
  int in[2] = {-1, -1}, out[2] = {-1, -1}, err[2] = {-1, -1};
  ~Pipes() {
    for (int* p : {in, out, err}) close_fd(p[0]), close_fd(p[1]);
  }
};

void connect_output(posix_spawn_file_actions_t& actions, int fd, ChildOutput how, int pipe_w) {
  switch (how) {
    case ChildOutput::inherit:
      break;
    case ChildOutput::to_stderr:
      posix_spawn_file_actions_adddup2(&actions, 2, fd);
      break;
    case ChildOutput::capture:
      posix_spawn_file_actions_adddup2(&actions, pipe_w, fd);
      break;
    case ChildOutput::discard:
      posix_spawn_file_actions_addopen(&actions, fd, "/dev/null", O_WRONLY, 0);
      break;
  }
}

// Spawns the child with stdin and the captured outputs on `pipes` (created here, O_CLOEXEC so that
// only the dup2'd copies reach the child). Returns the pid, or -1.
pid_t spawn(const ChildOptions& o, Pipes& pipes) {
  if (o.argv.empty()) return -1;
  if (!o.input.empty() && pipe2(pipes.in, O_CLOEXEC) != 0) return -1;
  if (o.out == ChildOutput::capture && pipe2(pipes.out, O_CLOEXEC) != 0) return -1;
  if (o.err == ChildOutput::capture && pipe2(pipes.err, O_CLOEXEC) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // dup2 clears O_CLOEXEC on the copy.
  if (!o.input.empty())
    posix_spawn_file_actions_adddup2(&actions, pipes.in[0], 0);
  else if (o.input_fd >= 0)
    posix_spawn_file_actions_adddup2(&actions, o.input_fd, 0);
  else
    posix_spawn_file_actions_addopen(
        &actions, 0, o.input_file.empty() ? "/dev/null" : o.input_file.c_str(), O_RDONLY, 0);
  connect_output(actions, 1, o.out, pipes.out[1]);
  connect_output(actions, 2, o.err, pipes.err[1]);
  // Last, so that input_file is relative to our directory.
  if (!o.cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, o.cwd.c_str());

  std::vector<std::string> env = child_environment(o.env), args = o.argv;
  std::vector<char*> envp = pointers(env), argp = pointers(args);
  pid_t pid = -1;
  int rc = posix_spawnp(&pid, argp[0], &actions, nullptr, argp.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close_fd(pipes.in[0]);
  close_fd(pipes.out[1]);
  close_fd(pipes.err[1]);
  return rc == 0 ? pid : -1;
}

// Feeds pipes.in and drains pipes.out and pipes.err together until both outputs end or the
// deadline (0: none) passes.
void pump(const ChildOptions& o, Pipes& pipes, ChildResult& r, double deadline) {
  size_t written = 0;
  if (pipes.in[1] >= 0) fcntl(pipes.in[1], F_SETFL, O_NONBLOCK);
  char buffer[65536];
  while (pipes.out[0] >= 0 || pipes.err[0] >= 0 || pipes.in[1] >= 0) {
    // A closed descriptor is -1, which poll skips.
    pollfd fds[3] = {
        {pipes.out[0], POLLIN, 0}, {pipes.err[0], POLLIN, 0}, {pipes.in[1], POLLOUT, 0}};
    int wait = 1000;
    if (deadline > 0) {
      double left = deadline - now_ms();
      if (left <= 0) return;
      wait = int(std::min(left + 1, double(wait)));
    }
    int polled = poll(fds, 3, wait);
    if (polled < 0 && errno != EINTR) return;
    if (polled <= 0) continue;
    for (int k = 0; k < 2; ++k) {
      if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      int& fd = k == 0 ? pipes.out[0] : pipes.err[0];
      ssize_t n = read(fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        close_fd(fd);
        continue;
      }
      std::string& text = k == 0 ? r.out : r.err;
      size_t keep = std::min(size_t(n), o.max_capture - std::min(o.max_capture, text.size()));
      text.append(buffer, keep);
      r.truncated = r.truncated || keep < size_t(n);
    }
    if (fds[2].revents & (POLLOUT | POLLERR | POLLHUP)) {
      ssize_t n = write(pipes.in[1], o.input.data() + written, o.input.size() - written);
      if (n > 0) written += size_t(n);
      if ((n < 0 && errno != EINTR && errno != EAGAIN) || written == o.input.size())
        close_fd(pipes.in[1]);  // done, or the child stopped reading (EPIPE)
    }
  }
}

double ms(const timeval& t) {
  return double(t.tv_sec) * 1e3 + double(t.tv_usec) / 1e3;
}

// Reaps pid into r, killing it first when the deadline (0: none) passes.
void reap(pid_t pid, double deadline, ChildResult& r) {
  int status = 0;
  rusage usage{};
  for (;;) {
    pid_t done = wait4(pid, &status, deadline > 0 ? WNOHANG : 0, &usage);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) return;
    if (deadline > 0 && now_ms() >= deadline) {
      kill(pid, SIGKILL);
      r.timed_out = true;
      while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
      }
      break;
    }
    if (done == 0) {
      timespec pause = {0, 5 * 1000 * 1000};
      nanosleep(&pause, nullptr);
    }
  }
  r.exit_code = WIFEXITED(status) && !r.timed_out ? WEXITSTATUS(status) : -1;
  r.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  r.cpu_ms = ms(usage.ru_utime) + ms(usage.ru_stime);
  r.max_rss_kib = usage.ru_maxrss;
}

}  // namespace

ChildResult run_child(const ChildOptions& options) {
  ChildResult r;
  const double start = now_ms();
  const double deadline = options.timeout_ms > 0 ? start + options.timeout_ms : 0;
  Pipes pipes;
  // A child that exits before reading all its input must not end us with SIGPIPE.
  struct sigaction ignore = {}, old = {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &old);
  pid_t pid = spawn(options, pipes);
  if (pid > 0) pump(options, pipes, r, deadline);
  close_fd(pipes.in[1]);
  sigaction(SIGPIPE, &old, nullptr);
  if (pid <= 0) return r;
  r.started = true;
  reap(pid, deadline, r);
  r.wall_ms = now_ms() - start;
  return r;
}

pid_t start_child(const ChildOptions& options) {
  ChildOptions o = options;
  o.input.clear();
  if (o.out == ChildOutput::capture) o.out = ChildOutput::inherit;
  if (o.err == ChildOutput::capture) o.err = ChildOutput::inherit;
  Pipes pipes;
  return spawn(o, pipes);
}

ChildResult wait_child(pid_t pid, int timeout_ms) {
  ChildResult r;
  if (pid <= 0) return r;
  r.started = true;
  const double start = now_ms();
  reap(pid, timeout_ms > 0 ? start + timeout_ms : 0, r);
  r.wall_ms = now_ms() - start;
  return r;
}

int run_helper(const std::vector<std::string>& argv, int timeout_ms, const std::string& input) {
  ChildOptions o;
  o.argv = argv;
  o.env = {"GIT_TERMINAL_PROMPT=0"};
  o.input = input;
  o.out = ChildOutput::to_stderr;
  o.timeout_ms = timeout_ms;
  return run_child(o).exit_code;
}

std::optional<std::string> run_helper_output(const std::vector<std::string>& argv, int timeout_ms,
                                             size_t max_bytes) {
  ChildOptions o;
  o.argv = argv;
  o.env = {"GIT_TERMINAL_PROMPT=0"};
  o.out = ChildOutput::capture;
  o.timeout_ms = timeout_ms;
  o.max_capture = max_bytes;
  ChildResult r = run_child(o);
  if (!r.ok() || r.truncated) return std::nullopt;
  return std::move(r.out);
}

}  // namespace meshlog
