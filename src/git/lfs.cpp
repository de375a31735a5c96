#include "git/lfs.hpp"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <vector>

extern char** environ;

namespace meshlog {

namespace {

constexpr std::string_view kPointerVersion = "version https://git-lfs.github.com/spec/v1";

struct ProcessResult {
  int status = -1;  // exit status, -1 when killed or not run
  std::string output;
};

class Fd {
 public:
  explicit Fd(int fd = -1) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) {
      close(fd_);
    }
    fd_ = -1;
  }

 private:
  int fd_;
};

int64_t now_ms() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return int64_t(ts.tv_sec) * 1000 + ts.tv_nsec / 1000000;
}

// Runs argv (looked up in PATH) with input on stdin, stdout captured, stderr discarded.
// Never blocks past timeout_ms: stdin and stdout are serviced together with poll, so a child
// that writes before reading cannot deadlock us, and a stuck child is killed.
ProcessResult run_process(const std::vector<std::string>& argv, std::string_view input,
                          int timeout_ms, std::size_t max_bytes) {
  ProcessResult result;
  int in_pipe[2], out_pipe[2];
  if (pipe2(in_pipe, O_CLOEXEC) != 0) {
    return result;
  }
  Fd in_read(in_pipe[0]), in_write(in_pipe[1]);
  if (pipe2(out_pipe, O_CLOEXEC) != 0) {
    return result;
  }
  Fd out_read(out_pipe[0]), out_write(out_pipe[1]);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in_read.get(), 0);
  posix_spawn_file_actions_adddup2(&actions, out_write.get(), 1);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);

  std::vector<std::string> env_strings;
  for (char** e = environ; e != nullptr && *e != nullptr; ++e) {
    if (std::strncmp(*e, "GIT_TERMINAL_PROMPT=", 20) != 0) {
      env_strings.emplace_back(*e);
    }
  }
  env_strings.emplace_back("GIT_TERMINAL_PROMPT=0");
  std::vector<char*> envp;
  for (std::string& s : env_strings) {
    envp.push_back(s.data());
  }
  envp.push_back(nullptr);
  std::vector<std::string> args = argv;
  std::vector<char*> argp;
  for (std::string& s : args) {
    argp.push_back(s.data());
  }
  argp.push_back(nullptr);

  pid_t pid = -1;
  int spawned = posix_spawnp(&pid, argp[0], &actions, nullptr, argp.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    return result;
  }
  in_read.reset();
  out_write.reset();
  fcntl(in_write.get(), F_SETFL, O_NONBLOCK);

  // A child that exits without reading its stdin would make our write raise SIGPIPE; block it
  // in this thread and swallow a pending one afterwards instead of changing the process's
  // signal disposition.
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);

  std::size_t written = 0;
  if (input.empty()) {
    in_write.reset();
  }
  bool killed = false;
  const int64_t deadline = now_ms() + timeout_ms;
  char buffer[65536];
  while (out_read.get() >= 0) {
    int64_t left = deadline - now_ms();
    if (left <= 0) {
      killed = true;
      break;
    }
    pollfd fds[2];
    nfds_t count = 0;
    fds[count++] = {out_read.get(), POLLIN, 0};
    if (in_write.get() >= 0) {
      fds[count++] = {in_write.get(), POLLOUT, 0};
    }
    int ready = poll(fds, count, static_cast<int>(std::min<int64_t>(left, 1000)));
    if (ready < 0 && errno != EINTR) {
      killed = true;
      break;
    }
    if (ready <= 0) {
      continue;
    }
    if (count == 2 && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
      ssize_t n = write(in_write.get(), input.data() + written, input.size() - written);
      if (n > 0) {
        written += static_cast<std::size_t>(n);
      }
      if ((n < 0 && errno != EAGAIN && errno != EINTR) || written == input.size()) {
        in_write.reset();  // done, or the child stopped reading: either way send EOF
      }
    }
    if (fds[0].revents & (POLLIN | POLLERR | POLLHUP)) {
      ssize_t n = read(out_read.get(), buffer, sizeof buffer);
      if (n > 0) {
        if (result.output.size() + static_cast<std::size_t>(n) > max_bytes) {
          killed = true;
          break;
        }
        result.output.append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
        out_read.reset();
      }
    }
  }
  in_write.reset();
  out_read.reset();
  // The child may close stdout and keep running: wait for it only until the deadline.
  int status = -1;  // not WIFEXITED: a child we failed to reap does not count as success
  while (!killed) {
    pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid || (done < 0 && errno != EINTR)) {
      break;
    }
    if (now_ms() >= deadline) {
      killed = true;
      break;
    }
    timespec pause = {0, 10 * 1000 * 1000};
    nanosleep(&pause, nullptr);
  }
  if (killed) {
    kill(pid, SIGKILL);
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  timespec zero = {0, 0};
  while (sigtimedwait(&pipe_set, nullptr, &zero) > 0) {
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  result.status = !killed && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace

bool is_lfs_pointer(std::string_view bytes) {
  if (bytes.size() >= 1024 || bytes.substr(0, kPointerVersion.size()) != kPointerVersion) {
    return false;
  }
  std::string_view rest = bytes.substr(kPointerVersion.size());
  if (rest.empty() || (rest[0] != '\n' && rest.substr(0, 2) != "\r\n")) {
    return false;
  }
  return rest.find("\noid ") != std::string_view::npos &&
         rest.find("\nsize ") != std::string_view::npos;
}

bool lfs_available(const LfsOptions& options) {
  ProcessResult result =
      run_process({options.git, "lfs", "version"}, {}, options.timeout_ms, 1 << 16);
  return result.status == 0;
}

std::optional<std::string> lfs_smudge(const std::string& workdir, std::string_view pointer,
                                      const LfsOptions& options) {
  if (!lfs_available(options)) {
    return std::nullopt;
  }
  ProcessResult result = run_process({options.git, "-C", workdir, "lfs", "smudge"}, pointer,
                                     options.timeout_ms, options.max_bytes);
  if (result.status != 0) {
    return std::nullopt;
  }
  return std::move(result.output);
}

}  // namespace meshlog
