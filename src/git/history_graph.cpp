#include "git/history_graph.hpp"

#include "util/run_child.hpp"

namespace meshlog {

std::optional<std::vector<GraphLine>> history_graph(const Repository& repo,
                                                    const WalkOptions& walk,
                                                    std::optional<size_t> max_count,
                                                    int lines_per_commit, bool renamed) {
  std::vector<std::string> argv = {"git", "--git-dir=" + repo.git_dir, "log", "--graph",
                                   "--color=never", "--no-show-signature"};
  // \x01 starts a commit's row, \x02 and \x03 its next lines: git pads each with the graph.
  argv.push_back(lines_per_commit > 1 ? "--format=%x01%H%n%x02%n%x03" : "--format=%x01%H");
  if (walk.history == HistoryMode::first_parent) argv.push_back("--first-parent");
  if (walk.history == HistoryMode::full) argv.push_back("--full-history");
  if (walk.follow && renamed) argv.push_back("--follow");
  if (max_count) argv.push_back("--max-count=" + std::to_string(*max_count));
  if (walk.skip > 0) argv.push_back("--skip=" + std::to_string(walk.skip));
  if (!walk.since.empty()) argv.push_back("--since=" + walk.since);
  if (!walk.until.empty()) argv.push_back("--until=" + walk.until);
  argv.push_back("--end-of-options");
  argv.insert(argv.end(), walk.revisions.begin(), walk.revisions.end());
  argv.push_back("--");
  argv.push_back(":(top,literal)" + walk.path);
  std::optional<std::string> text = run_helper_output(argv, 60 * 1000);
  if (!text) return std::nullopt;
  std::vector<GraphLine> lines;
  std::string last_commit;
  for (size_t at = 0; at < text->size();) {
    size_t end = text->find('\n', at);
    if (end == std::string::npos) end = text->size();
    std::string line = text->substr(at, end - at);
    at = end + 1;
    GraphLine out;
    size_t mark = line.find_first_of("\x01\x02\x03");
    if (mark == std::string::npos) {
      out.graph = line;
    } else {
      out.graph = line.substr(0, mark);
      out.line = line[mark];
      if (out.line == 1) last_commit = line.substr(mark + 1);
      out.commit = last_commit;
    }
    while (!out.graph.empty() && out.graph.back() == ' ' && out.line == 0) out.graph.pop_back();
    lines.push_back(std::move(out));
  }
  return lines;
}

}  // namespace meshlog
