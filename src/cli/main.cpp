// git-meshlog: parse the command line, dispatch, map the outcome to an exit code.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/run_blame.hpp"
#include "cli/run_cache.hpp"
#include "cli/run_check.hpp"
#include "cli/run_diff.hpp"
#include "cli/run_log.hpp"
#include "cli/run_no_index.hpp"
#include "cli/run_setup.hpp"
#include "cli/run_summary.hpp"
#include "util/errors.hpp"
#include "util/escape_text.hpp"

namespace {

// Subcommands take the words after their name and parse them themselves; anything else is the
// log command. A model file named like a subcommand is reached with `git meshlog -- diff`.
struct Subcommand {
  const char* name;
  int (*run)(const std::vector<std::string>&);
};
constexpr Subcommand kSubcommands[] = {
    {"diff", meshlog::run_diff},   {"summary", meshlog::run_summary},
    {"blame", meshlog::run_blame}, {"check", meshlog::run_check},
    {"setup", meshlog::run_setup}, {"cache", meshlog::run_cache},
};

// Whether `man -w git-meshlog` finds the page (its output and errors go to /dev/null).
bool man_page_installed() {
  pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    execlp("man", "man", "-w", "git-meshlog", static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace meshlog;
  bool subcommand = false;  // subcommands put their own usage into their usage errors
  try {
    std::vector<std::string> args(argv + 1, argv + argc);
    for (const Subcommand& sub : kSubcommands) {
      if (!args.empty() && args[0] == sub.name) {
        subcommand = true;
        return sub.run(std::vector<std::string>(args.begin() + 1, args.end()));
      }
    }
    Command cmd = parse_command(args);
    switch (cmd.kind) {
      case Command::Kind::help: std::fputs(kUsage, stdout); return 0;
      case Command::Kind::man:
        // `git meshlog --help` reaches us only when git did not open the page itself. Without
        // an installed page, man would exit 16 with "No manual entry": print the usage instead.
        if (man_page_installed()) execlp("man", "man", "git-meshlog", static_cast<char*>(nullptr));
        std::fputs(kUsage, stdout);
        return 0;
      case Command::Kind::version: std::printf("git-meshlog %s\n", MESHLOG_VERSION); return 0;
      case Command::Kind::no_index: return run_no_index(cmd);
      case Command::Kind::log: return run_log(cmd);
    }
  } catch (const FatalError& e) {
    // Messages quote paths, names and bytes from files: escaped line by line, so that none of
    // them drives the terminal while the message keeps its own line breaks.
    std::string message = e.what(), shown;
    for (size_t at = 0, end; at <= message.size(); at = end + 1) {
      end = std::min(message.find('\n', at), message.size());
      shown += escape_text(std::string_view(message).substr(at, end - at));
      if (end < message.size()) shown += '\n';
    }
    std::fprintf(stderr, "%s\n", shown.c_str());
    if (e.exit_code == kExitUsage && !subcommand) std::fprintf(stderr, "\n%s", kUsage);
    return e.exit_code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fatal: %s\n", escape_text(e.what()).c_str());
    return kExitFatal;
  }
  return kExitFatal;
}
