// render_blame: `git meshlog blame` — for every part of the newest analysed version, the commit
// that added it (through its flow) and the commit that last changed it, as text or JSON.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/timeline.hpp"
#include "history/report.hpp"
#include "render/style.hpp"

namespace meshlog {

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

// One line per part, newline-terminated:
//   part 12 "leg"  added 1a2b3c4 (Alice, 2024-03-01)  last changed 5d6e7f8 (Bob, 2024-03-04) moved
// Part labels are padded to one column; a copy says "as a duplicate of part K" after its commit;
// a part not changed after it was added says "never changed".
std::string render_blame(const Report& report, const std::vector<BlamedPart>& parts,
                         const Style& style);

// {"schema": "git-meshlog-blame/1", "path": …, "commit": <newest version's commit>,
//  "parts": [{"id": K, "name": "<source name>" | null, "group": G,
//             "added": {"commit", "short", "author", "date", "subject", "op", "template"},
//             "last_changed": {"commit", "short", "author", "date", "subject", "ops": [...]}
//                             | null}, …]}
// with one newline at the end. "template" is a flow id or null; ops use the log's JSON names.
std::string render_blame_json(const Report& report, const std::vector<BlamedPart>& parts);

}  // namespace meshlog
