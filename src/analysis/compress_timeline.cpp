// Based on: Doboš, Mitra, Steed, "3D Timeline" (2014), §5.3 Timeline Compression.
//
// Choices where the paper leaves room:
// - Instances of instances fold into the first template that is not itself instanced, so one row
//   shows a whole family.
// - The column collapse is greedy from left to right and checks a new step against the whole run,
//   not only its last step: otherwise A, B, A would merge into one column that edits A twice.
// - A step without events (identical keyframes) joins the run before it; a leading one joins the
//   run after it.
#include "analysis/compress_timeline.hpp"

#include <algorithm>
#include <unordered_set>

namespace meshlog {

CompressedTimeline compress_timeline(const Timeline& timeline, uint32_t frame_count,
                                     const CompressOptions& options) {
  CompressedTimeline out;
  const size_t n = timeline.flows.size();
  auto valid = [n](int64_t id) { return id >= 1 && static_cast<size_t>(id) <= n; };

  // instance_of[id]: the template of an instanced flow, 0 otherwise. born[id]: its duplication.
  std::vector<uint32_t> instance_of(n + 1, 0);
  std::vector<uint32_t> born(n + 1, 0);
  if (options.fold_instances) {
    for (const Event& event : timeline.events) {
      if (event.op != Op::instanced || !valid(event.flow) || !valid(event.template_flow) ||
          static_cast<uint32_t>(event.template_flow) == event.flow) {
        continue;
      }
      instance_of[event.flow] = static_cast<uint32_t>(event.template_flow);
      born[event.flow] = event.frame;
    }
  }
  // The row owner of every flow: follow templates to one that is not instanced. A chain longer
  // than the number of flows is a cycle (bad input), whose flows then stay rows of their own.
  std::vector<uint32_t> owner(n + 1, 0);
  for (uint32_t id = 1; id <= n; ++id) {
    uint32_t at = id;
    size_t hops = 0;
    while (instance_of[at] != 0 && hops <= n) {
      at = instance_of[at];
      ++hops;
    }
    owner[id] = instance_of[at] == 0 ? at : id;
  }
  for (uint32_t id = 1; id <= n; ++id) {
    if (owner[id] == id && instance_of[id] != 0) instance_of[id] = 0;  // cycle: not folded
  }

  std::vector<uint32_t> row_of(n + 1, 0);
  for (uint32_t id = 1; id <= n; ++id) {
    if (owner[id] != id) continue;
    row_of[id] = static_cast<uint32_t>(out.rows.size());
    out.rows.push_back({id, {}});
  }
  for (uint32_t id = 1; id <= n; ++id) {
    if (owner[id] != id) out.rows[row_of[owner[id]]].folded.push_back(id);
  }

  // Events kept, with the flow that owns them for the collision test.
  std::vector<std::pair<const Event*, uint32_t>> kept;
  for (const Event& event : timeline.events) {
    if (event.frame < 1 || event.frame >= frame_count || !valid(event.flow)) continue;
    const uint32_t flow_owner = owner[event.flow];
    if (flow_owner != event.flow && event.frame != born[event.flow]) continue;
    kept.emplace_back(&event, flow_owner);
  }
  if (frame_count < 2) return out;

  // Step j (frame j-1 -> j) for j in 1..n-1: the owners with events in it.
  std::vector<std::vector<uint32_t>> touched(frame_count);
  for (const auto& [event, flow_owner] : kept) touched[event->frame].push_back(flow_owner);

  std::vector<uint32_t> column_of(frame_count, 0);
  std::unordered_set<uint32_t> run;  // owners touched by the current column
  bool run_has_events = false;
  for (uint32_t j = 1; j < frame_count; ++j) {
    const auto& flows = touched[j];
    bool merge = false;
    if (!out.columns.empty()) {
      if (flows.empty()) {
        merge = options.merge_empty;
      } else if (!run_has_events) {
        // The run so far is empty steps only: joining it is the empty steps' own rule.
        merge = options.merge_empty;
      } else {
        merge = options.merge_disjoint &&
                std::none_of(flows.begin(), flows.end(),
                             [&run](uint32_t flow) { return run.count(flow) != 0; });
      }
    }
    if (merge) {
      out.columns.back().to = j;
    } else {
      out.columns.push_back({j - 1, j});
      run.clear();
      run_has_events = false;
    }
    run.insert(flows.begin(), flows.end());
    run_has_events = run_has_events || !flows.empty();
    column_of[j] = static_cast<uint32_t>(out.columns.size() - 1);
  }

  for (const auto& [event, flow_owner] : kept) {
    out.events.push_back({*event, row_of[flow_owner], column_of[event->frame]});
  }
  return out;
}

}  // namespace meshlog
