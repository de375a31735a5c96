// history_graph: git's own graph column (`git log --graph`) for the commits of a walk, so that
// `git meshlog --graph` draws exactly what git draws beside the same commits.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "git/repository.hpp"
#include "git/walk_history.hpp"

namespace meshlog {

// One line of git's graph: the graph characters, and for a commit's own lines the commit (40
// hex digits) and which of its lines this is (1 the commit's row, 2 the line after it, 3 the
// lines after that); lines between commits (a merge's "|\", a fork's "|/") have no commit.
struct GraphLine {
  std::string graph;
  std::string commit;
  int line = 0;
};

// Runs `git --git-dir=<dir> log --graph --color=never --format=<marks>` with the walk's
// history mode, --follow when `renamed` (git's --follow drops merges from the graph, so only
// when a rename is to be followed), revisions, -n/--skip (`max_count`, not the walk's context version),
// date limits and path, reading nothing else. `lines_per_commit` is 1 (--oneline) or 3.
// nullopt when git cannot run or fails.
std::optional<std::vector<GraphLine>> history_graph(const Repository& repo,
                                                    const WalkOptions& walk,
                                                    std::optional<size_t> max_count,
                                                    int lines_per_commit, bool renamed);

}  // namespace meshlog
