// render_log: the text view of a timeline — per frame a header, then the operations of the step
// that led to it, one line each, grouped by part.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "analysis/timeline.hpp"
#include "history/report.hpp"
#include "render/style.hpp"

namespace meshlog {

// `part 12 "leg"`, coloured by flow.
std::string part_label(const Timeline& timeline, uint32_t flow_id, const Style& style);

// The lines (without indentation or newline) describing the events of one part in one step, in op
// order. A duplicate's `translated` is folded into its `duplicated` line (as the offset from its
// template), and a repeated copy's `duplicated` into its `repeated copy` line.
std::vector<std::string> describe_part_events(const Timeline& timeline,
                                              const std::vector<const Event*>& events,
                                              const Scale& scale, const Style& style);

// The lines of one step: describe_part_events of every part (flow 0: the model itself), parts
// with the same name and the same description folded into one line.
std::vector<std::string> describe_step(const Timeline& timeline,
                                       const std::map<uint32_t, std::vector<const Event*>>& by_flow,
                                       const Scale& scale, const Style& style);

// A part missing from some versions between two where it exists (hidden, or joined to another
// part for a while): correspond keeps its flow across the gap (§5's frame skipping), so no
// event says so, and the log names the gap itself. Analysed frame indices; absent in
// [from, back).
struct Absence {
  uint32_t flow = 0;      // flow id
  uint32_t from = 0;      // first frame without the part
  uint32_t back = 0;      // the frame where it is back
  uint32_t versions = 0;  // how many versions were without it
};

// Every gap of every flow, by flow id then frame. step_from[k]: the analysed frame that frame
// k's step is from (-1: none), so a gap is counted along the parent links of a branching
// history (a version on another branch is no gap); empty for a straight history (k - 1).
std::vector<Absence> absences(const Timeline& timeline, const std::vector<int32_t>& step_from = {});

// The log of every frame in report order, newline-terminated lines.
std::string render_log(const Report& report, const Style& style);

// The log after §5.3's compression: one entry per merged step, instances shown on their
// template's line.
std::string render_compressed_log(const Report& report, const Style& style);

}  // namespace meshlog
