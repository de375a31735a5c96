#include "cli/analyze_report.hpp"

#include "analysis/analyze.hpp"

namespace meshlog {

// Appends `part`, analysed over keyframes [first, first + n), to `whole`.
static void join(Timeline& whole, Timeline part, uint32_t first) {
  uint32_t id_offset = uint32_t(whole.flows.size());
  for (Flow& flow : part.flows) {
    flow.id += id_offset;
    flow.group += id_offset;
    for (auto& fc : flow.components) fc.first += first;
    whole.flows.push_back(std::move(flow));
  }
  for (auto& ids : part.flow_of) {
    for (uint32_t& id : ids) id += id_offset;
    whole.flow_of.push_back(std::move(ids));
  }
  for (Event& e : part.events) {
    e.frame += first;
    e.flow += id_offset;
    if (e.template_flow >= 0) e.template_flow += int32_t(id_offset);
    whole.events.push_back(e);
  }
}

void analyze_report(Report& report, const AnalysisOptions& options) {
  report.timeline = Timeline{};
  size_t k = 0;  // next analysed keyframe
  size_t n = report.keyframes.size();
  while (k < n) {
    // The segment runs until the first analysed frame that comes after a deletion.
    size_t end = k + 1;
    for (; end < n; ++end) {
      bool deleted_between = false;
      for (uint32_t f = report.analysed[end - 1] + 1; f < report.analysed[end]; ++f)
        deleted_between = deleted_between || report.frames[f].deleted;
      if (deleted_between) break;
    }
    if (k == 0 && end == n) {
      report.timeline = analyze(report.keyframes, options);  // one segment: no copy
      break;
    }
    std::vector<Keyframe> segment(report.keyframes.begin() + long(k),
                                  report.keyframes.begin() + long(end));
    join(report.timeline, analyze(segment, options), uint32_t(k));
    if (k > 0) report.frames[report.analysed[k]].segment_start = true;
    k = end;
  }
}

}  // namespace meshlog
