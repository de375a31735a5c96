// build_flows: chains of the correspondence -> the rows of Φ (eq. 5), sorted as §5 says: an
// earlier first frame first, then more entries, then file order.
#pragma once

#include <vector>

#include "analysis/correspond.hpp"
#include "analysis/keyframe.hpp"
#include "analysis/timeline.hpp"

namespace meshlog {

// Returns a Timeline with flows and flow_of filled and no events. Flow::group is the flow's own
// id (detect_operations links duplicates); Flow::name is the source name of its newest component.
Timeline build_flows(const std::vector<Keyframe>& frames, const Correspondence& correspondence);

}  // namespace meshlog
