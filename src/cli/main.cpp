// git-meshlog: parse the command line, dispatch, map the outcome to an exit code.
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/run_log.hpp"
#include "cli/run_no_index.hpp"
#include "util/errors.hpp"

int main(int argc, char** argv) {
  using namespace meshlog;
  try {
    Command cmd = parse_command(std::vector<std::string>(argv + 1, argv + argc));
    switch (cmd.kind) {
      case Command::Kind::help: std::fputs(kUsage, stdout); return 0;
      case Command::Kind::man:
        // `git meshlog --help` reaches us only when git did not open the page itself.
        execlp("man", "man", "git-meshlog", static_cast<char*>(nullptr));
        std::fputs(kUsage, stdout);
        return 0;
      case Command::Kind::version: std::printf("git-meshlog %s\n", MESHLOG_VERSION); return 0;
      case Command::Kind::no_index: return run_no_index(cmd);
      case Command::Kind::log: return run_log(cmd);
    }
  } catch (const FatalError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    if (e.exit_code == kExitUsage) std::fprintf(stderr, "\n%s", kUsage);
    return e.exit_code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fatal: %s\n", e.what());
    return kExitFatal;
  }
  return kExitFatal;
}
