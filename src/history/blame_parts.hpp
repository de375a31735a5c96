// blame_parts: for every part of the newest analysed version, the version that added it (through
// its flow) and the newest version that changed it — what `git meshlog blame` and the HTML page's
// blame say.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "analysis/timeline.hpp"
#include "history/report.hpp"

namespace meshlog {

// Whether `op` makes a part as a copy of another: duplicated, instanced, repeated_copy.
bool is_copy(Op op);

struct BlamedPart {
  uint32_t flow = 0;
  // Index into report.frames of the version where the flow starts: the commit that added the
  // part (a duplicate's flow starts where it was copied; a moved part keeps its flow).
  uint32_t added_frame = 0;
  // How it came: added, or duplicated / instanced / repeated_copy from template_flow.
  Op added_op = Op::added;
  int32_t template_flow = -1;
  // Index into report.frames of the newest version after added_frame where the part changed
  // (moved, resized, polycount), with the operations of that version in op order; nullopt when
  // it never changed after it was added.
  std::optional<uint32_t> changed_frame;
  std::vector<Op> changed_ops;
};

// Where flow `id` came from and its last change. Precondition: the report is analysed and the
// flow exists (1 <= id <= flows.size()) with at least one component.
BlamedPart blame_flow(const Report& report, uint32_t id);

// The parts (flows) of the newest keyframe, by ascending flow id.
// Precondition: the report is analysed (analyze_report) and has at least one keyframe.
std::vector<BlamedPart> blame_parts(const Report& report);

}  // namespace meshlog
