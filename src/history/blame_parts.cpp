#include "history/blame_parts.hpp"

#include <algorithm>
#include <cassert>
#include <set>

namespace meshlog {

bool is_copy(Op op) {
  return op == Op::duplicated || op == Op::instanced || op == Op::repeated_copy;
}

BlamedPart blame_flow(const Report& report, uint32_t id) {
  const Timeline& t = report.timeline;
  assert(id >= 1 && id <= t.flows.size() && !t.flows[id - 1].components.empty());
  const Flow& flow = t.flows[id - 1];
  uint32_t first = flow.components.front().first;
  BlamedPart p;
  p.flow = id;
  p.added_frame = report.analysed[first];
  int32_t changed = -1;
  for (const Event& e : t.events) {
    if (e.flow != id) continue;
    // At the first frame the events say how the part came (a duplicate's `translated` is its
    // offset from the template, not a move).
    if (e.frame == first) {
      if (is_copy(e.op) && p.added_op == Op::added) {
        p.added_op = e.op;
        p.template_flow = e.template_flow;
      }
      continue;
    }
    if (e.op == Op::added || e.op == Op::deleted || is_copy(e.op)) continue;
    if (int32_t(e.frame) > changed) {
      changed = int32_t(e.frame);
      p.changed_ops.clear();
    }
    if (int32_t(e.frame) == changed) p.changed_ops.push_back(e.op);
  }
  if (changed >= 0) {
    p.changed_frame = report.analysed[size_t(changed)];
    std::sort(p.changed_ops.begin(), p.changed_ops.end());
    p.changed_ops.erase(std::unique(p.changed_ops.begin(), p.changed_ops.end()),
                        p.changed_ops.end());
  }
  return p;
}

std::vector<BlamedPart> blame_parts(const Report& report) {
  assert(!report.keyframes.empty());
  const Timeline& t = report.timeline;
  size_t newest = report.keyframes.size() - 1;
  std::set<uint32_t> present(t.flow_of[newest].begin(), t.flow_of[newest].end());
  std::vector<BlamedPart> parts;
  for (uint32_t id : present) {
    if (id == 0 || id > t.flows.size() || t.flows[id - 1].components.empty()) continue;
    parts.push_back(blame_flow(report, id));
  }
  return parts;
}

}  // namespace meshlog
