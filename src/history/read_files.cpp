#include "history/read_files.hpp"

#include "history/analyze_report.hpp"
#include "history/load_frames.hpp"
#include "history/read_disk_file.hpp"
#include "util/progress.hpp"

namespace meshlog {

Report read_files(const std::vector<std::string>& files, const AnalysisOptions& options,
                  const ReadLimits& limits, std::optional<size_t> max_count, bool progress) {
  // -n keeps the newest n files, and reads the one before them as context for the first step,
  // as the log does.
  size_t first = 0;
  if (max_count && files.size() > *max_count + 1) first = files.size() - *max_count - 1;
  std::vector<FrameSource> sources;
  for (size_t i = 0; i < files.size(); ++i) {
    const std::string& path = files[i];
    // A missing, unreadable or special path (a directory, /dev/zero, a FIFO) is the user's
    // typo, not a damaged keyframe: stop at once, like git.
    require_regular_file(path);
    if (i < first) continue;
    FrameSource src;
    src.name = path;
    src.file_name = path;
    src.read = [path, &limits] { return read_disk_file(path, limits); };
    src.read_sibling = disk_siblings(path, limits);
    sources.push_back(std::move(src));
  }
  Report report;
  {
    Progress counter(progress, "Reading keyframes");
    load_frames(sources, options, report, &counter, limits);
  }
  analyze_report(report, options);
  bool has_context = max_count && report.frames.size() > *max_count;
  if (has_context) report.frames[0].context = true;
  for (FrameInfo& f : report.frames) f.short_id = f.name;  // the log's header names the file
  return report;
}

}  // namespace meshlog
