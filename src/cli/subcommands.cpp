#include "cli/subcommands.hpp"

#include "cli/command.hpp"
#include "cli/run_blame.hpp"
#include "cli/run_cache.hpp"
#include "cli/run_check.hpp"
#include "cli/run_diff.hpp"
#include "cli/run_log.hpp"
#include "cli/run_setup.hpp"
#include "cli/run_summary.hpp"
#include "util/edit_distance.hpp"

namespace meshlog {

std::span<const Subcommand> subcommands() {
  static const Subcommand table[] = {
      {"", "the part-level history of a model", run_log, kLogOptions, kUsage},
      {"diff", "the part operations between two versions", run_diff, kDiffOptions, kDiffUsage},
      {"summary", "a line-oriented part summary of a model (a textconv driver)", run_summary,
       kSummaryOptions, kSummaryUsage},
      {"blame", "the commit that added and the commit that last changed each part", run_blame,
       kBlameOptions, kBlameUsage},
      {"check", "exit 0 when a part is unchanged, for git bisect run", run_check, kCheckOptions,
       kCheckUsage},
      {"setup", "write the git integration into the repository or user config", run_setup,
       kSetupOptions, kSetupUsage},
      {"cache", "share the keyframe cache as notes on refs/notes/meshlog", run_cache,
       kCacheOptions, kCacheUsage},
  };
  return table;
}

const Subcommand& find_subcommand(const std::vector<std::string>& args) {
  for (const Subcommand& sub : subcommands())
    if (!sub.name.empty() && !args.empty() && args[0] == sub.name) return sub;
  return subcommands()[0];
}

const Subcommand* nearest_subcommand(std::string_view word) {
  for (const Subcommand& sub : subcommands())
    if (!sub.name.empty() && edit_distance(word, sub.name, 2) <= 2) return &sub;
  return nullptr;
}

}  // namespace meshlog
