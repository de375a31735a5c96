// absences: the versions a part is missing from between two where it exists, along the steps of
// the history (what the log calls "not in this version" and "back").
#pragma once

#include <cstdint>
#include <vector>

#include "analysis/timeline.hpp"

namespace meshlog {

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

}  // namespace meshlog
