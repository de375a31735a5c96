#include "support/report_of.hpp"

#include "history/analyze_report.hpp"
#include "history/load_frames.hpp"

namespace meshlog::test {

Report report_of(const std::vector<std::pair<std::string, std::string>>& versions) {
  std::vector<FrameSource> sources;
  for (const auto& [name, bytes] : versions) {
    FrameSource s;
    s.name = s.file_name = name;
    s.read = [bytes] { return bytes; };
    sources.push_back(std::move(s));
  }
  Report report;
  AnalysisOptions options;
  load_frames(sources, options, report);
  analyze_report(report, options);
  return report;
}

}  // namespace meshlog::test
