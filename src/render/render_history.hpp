// render_history: the `git meshlog <path>` views of a Report whose frames are commits — the full
// log, --oneline and --stat.
#pragma once

#include <string>

#include "git/history_graph.hpp"
#include "history/report.hpp"
#include "render/style.hpp"

namespace meshlog {

enum class HistoryView { full, oneline, stat };

struct HistoryOptions {
  HistoryView view = HistoryView::full;
  bool newest_first = true;  // git log's order; --reverse gives oldest first
  bool range_limited = false;  // -n, --skip, --since or a range cut older versions off
  // --graph: git's graph lines for these commits (newest first); each version's lines are
  // printed beside its commit's, and the lines between commits as they are.
  const std::vector<GraphLine>* graph = nullptr;
};

std::string render_history(const Report& report, const HistoryOptions& options,
                           const Style& style);

// The --oneline summary of one step's events: "+3 parts, -1, 2 moved, 1 ×4 copy".
std::string count_operations(const std::vector<const Event*>& events);

}  // namespace meshlog
