// Based on: Doboš, Mitra, Steed 2014, "3D Timeline", §5 (the flow matrix Φ of eq. 5 and its row
// order).
#include "analysis/build_flows.hpp"

#include <algorithm>
#include <cstddef>

namespace meshlog {

Timeline build_flows(const std::vector<Keyframe>& frames, const Correspondence& correspondence) {
  Timeline timeline;
  const size_t n = frames.size();
  // next[j][c]: the component continuing c of frame j, as (frame, component); frame -1 if none.
  std::vector<std::vector<Link>> next(n);
  std::vector<std::vector<uint8_t>> has_pred(n);
  for (size_t j = 0; j < n; ++j) {
    next[j].assign(frames[j].components.size(), Link{});
    has_pred[j].assign(frames[j].components.size(), 0);
  }
  // A link is kept only when it points back in time to an existing component that nothing else
  // continues yet; a malformed correspondence then degrades into more flows, never a cycle.
  for (size_t j = 0; j < n && j < correspondence.pred.size(); ++j) {
    const std::vector<Link>& pred = correspondence.pred[j];
    for (size_t c = 0; c < pred.size() && c < frames[j].components.size(); ++c) {
      const Link link = pred[c];
      if (!link.ok() || static_cast<size_t>(link.frame) >= j || link.component < 0) continue;
      const auto f = static_cast<size_t>(link.frame);
      const auto p = static_cast<size_t>(link.component);
      if (p >= next[f].size() || next[f][p].ok()) continue;
      next[f][p] = {static_cast<int32_t>(j), static_cast<int32_t>(c)};
      has_pred[j][c] = 1;
    }
  }

  std::vector<Flow> flows;
  for (size_t j = 0; j < n; ++j) {
    for (size_t c = 0; c < has_pred[j].size(); ++c) {
      if (has_pred[j][c]) continue;
      Flow flow;
      Link at{static_cast<int32_t>(j), static_cast<int32_t>(c)};
      // Each step moves strictly forward in time, so the walk ends within n steps.
      while (at.ok()) {
        const auto f = static_cast<uint32_t>(at.frame);
        const auto k = static_cast<uint32_t>(at.component);
        flow.components.push_back({f, k});
        at = next[f][k];
      }
      flows.push_back(std::move(flow));
    }
  }
  // §5: present in an earlier column first, then more entries; then file order in the first
  // frame, which makes the order total (two flows cannot start at the same component).
  std::sort(flows.begin(), flows.end(), [](const Flow& a, const Flow& b) {
    const auto& [fa, ca] = a.components.front();
    const auto& [fb, cb] = b.components.front();
    if (fa != fb) return fa < fb;
    if (a.components.size() != b.components.size()) {
      return a.components.size() > b.components.size();
    }
    return ca < cb;
  });

  timeline.flow_of.resize(n);
  for (size_t j = 0; j < n; ++j) timeline.flow_of[j].assign(frames[j].components.size(), 0);
  for (size_t k = 0; k < flows.size(); ++k) {
    Flow& flow = flows[k];
    flow.id = static_cast<uint32_t>(k + 1);
    flow.group = flow.id;
    const auto& [last_frame, last_component] = flow.components.back();
    const Keyframe& newest = frames[last_frame];
    if (const std::string* name = newest.name_of(last_component)) flow.name = *name;
    for (const auto& [f, c] : flow.components) timeline.flow_of[f][c] = flow.id;
  }
  timeline.flows = std::move(flows);
  return timeline;
}

}  // namespace meshlog
