// git-meshlog: find the subcommand, build its invocation, run it, map the outcome to an exit code.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/invocation.hpp"
#include "cli/subcommands.hpp"
#include "util/errors.hpp"
#include "util/escape_text.hpp"
#include "util/keep_freed_memory.hpp"

int main(int argc, char** argv) {
  using namespace meshlog;
  keep_freed_memory();
  std::vector<std::string> args(argv + 1, argv + argc);
  const Subcommand& sub = find_subcommand(args);
  if (!sub.name.empty()) args.erase(args.begin());
  try {
    Invocation invocation(std::move(args));
    return sub.run(invocation);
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
    if (e.exit_code == kExitUsage) std::fprintf(stderr, "\n%s", sub.usage);
    return e.exit_code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fatal: %s\n", escape_text(e.what()).c_str());
    return kExitFatal;
  }
}
