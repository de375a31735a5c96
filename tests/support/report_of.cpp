#include "support/report_of.hpp"

#include "history/analyze_report.hpp"
#include "history/load_frames.hpp"

namespace meshlog::test {

Report report_of(const std::vector<std::pair<std::string, std::string>>& versions) {
  std::vector<FrameSource> sources;
  for (const auto& [name, bytes] : versions) {
    FrameSource s;
    s.name = s.file_name = name;
    // Copied by an init-capture: clang 14 (the sanitizer build's) cannot capture a structured
    // binding.
    s.read = [bytes = bytes] { return bytes; };
    sources.push_back(std::move(s));
  }
  Report report;
  AnalysisOptions options;
  load_frames(sources, options, report);
  analyze_report(report, options);
  return report;
}

}  // namespace meshlog::test
