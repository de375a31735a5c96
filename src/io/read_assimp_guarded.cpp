// Based on: the sandboxing pattern of fuzzing harnesses and of image decoders in browsers — run
// the parser of untrusted input in a process of its own under setrlimit(2) limits, and take only
// a checked, serialised result back (Linux: fork(2), setrlimit(2), socketpair(2), wait4(2)).
#include "io/read_assimp_guarded.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <new>

#include "io/assimp_library.hpp"
#include "io/mesh_wire.hpp"
#include "io/read_assimp.hpp"
#include "util/format_bytes.hpp"

// A build with AddressSanitizer (scripts/test-sanitizers.sh, the fuzz targets): Clang says so
// with __has_feature, GCC with __SANITIZE_ADDRESS__.
#if defined(__SANITIZE_ADDRESS__)
#define MESHLOG_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MESHLOG_ASAN 1
#endif
#endif
#ifdef MESHLOG_ASAN
#include <sanitizer/common_interface_defs.h>
#endif

namespace meshlog {
namespace {

// The child's exit code when operator new failed: the address-space limit was reached.
constexpr int kExitOutOfMemory = 3;
// The child's exit code when a sanitizer runtime stopped it (a memory error or undefined
// behaviour, in the importer or in read_assimp); only a sanitizer build has one.
constexpr int kExitSanitizer = 4;
constexpr size_t kHeaderBytes = 9;  // type byte, uint64 payload length
constexpr size_t kMaxPathBytes = 4096;

// Writes all of `data`; false when the other side is gone (no SIGPIPE: MSG_NOSIGNAL).
bool send_all(int fd, std::string_view data) {
  while (!data.empty()) {
    ssize_t n = send(fd, data.data(), data.size(), MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data.remove_prefix(size_t(n));
  }
  return true;
}

bool send_message(int fd, char type, std::string_view payload) {
  char header[kHeaderBytes];
  header[0] = type;
  uint64_t size = payload.size();
  std::memcpy(header + 1, &size, 8);
  return send_all(fd, std::string_view(header, kHeaderBytes)) && send_all(fd, payload);
}

bool recv_all(int fd, char* out, size_t size) {
  while (size > 0) {
    ssize_t n = recv(fd, out, size, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    out += n;
    size -= size_t(n);
  }
  return true;
}

// The child's side: a sibling is asked for and waited for; the parent answers 'Y' + bytes or 'N'.
std::optional<std::string> ask_parent(int fd, std::string_view path) {
  if (path.size() > kMaxPathBytes || !send_message(fd, 'S', path)) return std::nullopt;
  char header[kHeaderBytes];
  if (!recv_all(fd, header, kHeaderBytes) || header[0] != 'Y') return std::nullopt;
  uint64_t size;
  std::memcpy(&size, header + 1, 8);
  std::string bytes(size, '\0');
  if (!recv_all(fd, bytes.data(), size)) return std::nullopt;
  return bytes;
}

void exit_out_of_memory() {
  _exit(kExitOutOfMemory);
}

// Field 0 of /proc/self/statm: the address space mapped now (the fork copied the parent's);
// field 1: the resident part of it. Plain system calls, no allocation: a sanitizer's death
// callback reads it when the allocator has just failed.
uint64_t statm_bytes(int field) {
  char text[128];
  ssize_t n = -1;
  int fd = open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd >= 0) {
    n = read(fd, text, sizeof text - 1);
    close(fd);
  }
  if (n <= 0) return 0;
  text[n] = '\0';
  unsigned long long pages[2] = {0, 0};
  if (std::sscanf(text, "%llu %llu", &pages[0], &pages[1]) != 2) return 0;
  return uint64_t(pages[field]) * uint64_t(sysconf(_SC_PAGESIZE));
}

#ifdef MESHLOG_ASAN
// The child's address space when it started and the limit it may grow by: a sanitizer's death
// callback takes no arguments, so child_main leaves them here (the child's own copy).
uint64_t sanitized_child_base = 0, sanitized_child_limit = 0;

// Runs when the sanitizer runtime has printed its report (to the child's /dev/null) and would
// end the process: exits with a code the parent knows, instead of the runtime's own or a host's
// death callback (libFuzzer's would write the input out as a crash of its target). At the
// address-space limit ASan's allocator dies too ("Failed to mmap", or an out-of-memory report)
// instead of returning null; a runaway import that doubles its buffers has used more than a
// third of the limit when the next request fails, so past a quarter it is the limit.
void exit_sanitizer_report() {
  const bool exhausted = statm_bytes(0) > sanitized_child_base + sanitized_child_limit / 4;
  _exit(exhausted ? kExitOutOfMemory : kExitSanitizer);
}
#endif

[[noreturn]] void child_main(int fd, std::string_view bytes, std::string_view hint,
                             const ReadLimits& limits) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  int null = open("/dev/null", O_RDWR);
  for (int std_fd : {0, 1, 2}) dup2(null, std_fd);
  // Descriptors of other threads' children and of the parent's files are not ours to hold.
  if (fd > 3) close_range(3, unsigned(fd) - 1, 0);
  close_range(unsigned(fd) + 1, ~0u, 0);
  // A crash of the importer kills the child with its signal, whatever handlers the parent had
  // (a sanitizer runtime's or libFuzzer's would report and exit instead).
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) std::signal(sig, SIG_DFL);
#ifdef MESHLOG_ASAN
  __sanitizer_set_death_callback(exit_sanitizer_report);
#endif
  rlimit none{0, 0};
  setrlimit(RLIMIT_CORE, &none);
  rlimit cpu{limits.importer_cpu_seconds, limits.importer_cpu_seconds + 1};
  setrlimit(RLIMIT_CPU, &cpu);
  const uint64_t base = statm_bytes(0), as = base + limits.importer_memory;
#ifdef MESHLOG_ASAN
  sanitized_child_base = base;
  sanitized_child_limit = limits.importer_memory;
#endif
  rlimit memory{as, as};
  setrlimit(RLIMIT_AS, &memory);
  std::set_new_handler(exit_out_of_memory);

  SiblingReader siblings = [fd](std::string_view path) { return ask_parent(fd, path); };
  LoadResult result = read_assimp(bytes, hint, siblings);
  send_message(fd, 'R', encode_load_result(result));
  _exit(0);
}

std::string signal_name(int sig) {
  switch (sig) {
    case SIGSEGV:
      return "SIGSEGV";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGILL:
      return "SIGILL";
    case SIGABRT:
      return "SIGABRT";
    case SIGKILL:
      return "SIGKILL";
    default:
      return fmt::format("signal {}", sig);
  }
}

}  // namespace

std::string importer_name(std::string_view ext) {
  if (ext.empty()) return "Assimp";
  std::string e(ext);
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (e == "dae" || e == "zae") return "COLLADA";
  if (e == "gltf" || e == "glb") return "glTF";
  if (e == "blend") return "Blender";
  if (e == "x") return "DirectX";
  if (e == "lwo" || e == "lws") return "LightWave";
  for (char& c : e) c = char(std::toupper(static_cast<unsigned char>(c)));
  return e;
}

LoadResult read_assimp_guarded(std::string_view bytes, std::string_view hint,
                               const SiblingReader& read_sibling, const ReadLimits& limits) {
  std::string label = hint.empty() ? "assimp" : std::string(hint.substr(0, 32));
  for (char& c : label) c = char(std::tolower(static_cast<unsigned char>(c)));
  std::string importer = importer_name(label == "assimp" ? "" : label);
  LoadResult result;
  result.mesh.format = label;
  auto fail = [&](std::string why) {
    result = LoadResult{};
    result.mesh.format = label;
    result.error = fmt::format("{}: the {} importer {}", label, importer, why);
    return result;
  };

  // Loaded here, before fork(): the child of a process with other threads must not load a
  // library itself (another thread may have held the loader's lock at the fork).
  std::string missing;
  if (!assimp_library(&missing)) {
    result.error = fmt::format("{}: {}", label, missing);
    return result;
  }

  uint64_t resident_before = statm_bytes(1);
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    return fail(fmt::format("could not be started ({})", std::strerror(errno)));
  pid_t pid = fork();
  if (pid < 0) {
    int err = errno;
    close(fds[0]);
    close(fds[1]);
    return fail(fmt::format("could not be started ({})", std::strerror(err)));
  }
  if (pid == 0) {
    close(fds[0]);
    child_main(fds[1], bytes, hint, limits);
  }
  close(fds[1]);
  int fd = fds[0];

  // 40 bytes a triangle is more than mesh_wire needs for a mesh within the triangle budget
  // (3 positions of 24 bytes are shared by ~2 triangles on average; 12 + 4 for the triangle).
  const uint64_t max_reply = 64 * 1024 + 40 * limits.max_triangles;
  auto deadline =
      std::chrono::steady_clock::now() + std::chrono::seconds(limits.importer_wall_seconds);
  std::string buffer, reply;
  bool replied = false, timed_out = false, too_big = false;
  char chunk[1 << 16];
  while (!replied) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fd, POLLIN, 0};
    int ready = poll(&p, 1, int(std::min<int64_t>(left.count(), 1 << 30)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue;  // the deadline check above ends it
    ssize_t n = recv(fd, chunk, sizeof chunk, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the child is gone
    buffer.append(chunk, size_t(n));
    while (buffer.size() >= kHeaderBytes && !replied) {
      uint64_t size;
      std::memcpy(&size, buffer.data() + 1, 8);
      char type = buffer[0];
      if ((type == 'S' && size > kMaxPathBytes) || (type == 'R' && size > max_reply) ||
          (type != 'S' && type != 'R')) {
        too_big = true;
        break;
      }
      if (buffer.size() - kHeaderBytes < size) break;
      std::string payload = buffer.substr(kHeaderBytes, size);
      buffer.erase(0, kHeaderBytes + size);
      if (type == 'R') {
        reply = std::move(payload);
        replied = true;
      } else {
        std::optional<std::string> sibling;
        if (read_sibling && limits.max_bytes > 0) sibling = read_sibling(payload);
        if (sibling && sibling->size() > limits.max_bytes) sibling.reset();
        if (sibling)
          send_message(fd, 'Y', *sibling);
        else
          send_message(fd, 'N', {});
      }
    }
    if (too_big) break;
  }
  if (!replied) kill(pid, SIGKILL);
  close(fd);
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }

  std::string memory = format_bytes(limits.importer_memory);
  if (timed_out)
    return fail(
        fmt::format("did not finish within {} s on this file", limits.importer_wall_seconds));
  if (too_big) return fail("sent back a malformed or oversized reply for this file");
  if (WIFEXITED(status) && WEXITSTATUS(status) == kExitOutOfMemory)
    return fail(fmt::format("needed more than {} on this file", memory));
  if (WIFEXITED(status) && WEXITSTATUS(status) == kExitSanitizer)
    return fail(
        "made a memory error or undefined behaviour on this file (stopped by the sanitizer)");
  if (WIFSIGNALED(status)) {
    int sig = WTERMSIG(status);
    if (sig == SIGXCPU)
      return fail(fmt::format("needed more than {} s of CPU time on this file",
                              limits.importer_cpu_seconds));
    // malloc returning null at the address-space limit crashes C code: say what ran out.
    if (uint64_t(usage.ru_maxrss) * 1024 > resident_before + limits.importer_memory / 10 * 9)
      return fail(fmt::format("needed more than {} on this file", memory));
    if (sig == SIGABRT) return fail("aborted on this file");
    return fail(fmt::format("crashed on this file ({})", signal_name(sig)));
  }
  if (!replied) return fail("exited without an answer on this file");
  auto decoded = decode_load_result(reply);
  if (!decoded) return fail("sent back a malformed or oversized reply for this file");
  return std::move(*decoded);
}

}  // namespace meshlog
