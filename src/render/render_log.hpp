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

// The log of every frame in report order, newline-terminated lines.
std::string render_log(const Report& report, const Style& style);

// The log after §5.3's compression: one entry per merged step, instances shown on their
// template's line.
std::string render_compressed_log(const Report& report, const Style& style);

}  // namespace meshlog
