// compress_timeline: the two collapses of §5.3, rows (instances folded into their templates) and
// columns (neighbouring steps whose operations touch different flows merged).
#pragma once

#include <cstdint>
#include <vector>

#include "analysis/timeline.hpp"

namespace meshlog {

struct CompressOptions {
  bool fold_instances = true;  // row-wise: an instanced flow becomes part of its template's row
  bool merge_disjoint = true;  // column-wise: merge steps whose event flows do not overlap
  bool merge_empty = true;     // column-wise: a step without events joins its neighbour
};

// A column spans the keyframes from..to (from < to), i.e. the steps from -> from+1, ..., to-1 -> to.
// An event of frame j (see Event::frame) lies in the column with from < j <= to.
struct TimelineColumn {
  uint32_t from = 0;
  uint32_t to = 0;
};

// A row is one flow that was not folded, with the instanced flows folded into it.
struct TimelineRow {
  uint32_t flow = 0;               // flow id
  std::vector<uint32_t> folded;    // ids of the instanced flows shown by this row, ascending
};

struct PlacedEvent {
  Event event;
  uint32_t row = 0;     // index into CompressedTimeline::rows
  uint32_t column = 0;  // index into CompressedTimeline::columns
};

struct CompressedTimeline {
  std::vector<TimelineColumn> columns;  // in time order, together covering keyframes 0..n-1
  std::vector<TimelineRow> rows;        // in flow id order
  std::vector<PlacedEvent> events;      // in the timeline's event order
};

// timeline: flows (flows[k].id == k + 1) and events from detect_operations; instanced events name
//   the template in template_flow.
// frame_count: the number of keyframes n. Events outside frames 1..n-1 or naming unknown flows are
//   dropped.
// A folded flow keeps only its events of the frame where it appeared (its duplication, shown on
//   the template's row); its later events equal its template's by definition of instancing.
// Columns are merged greedily from the first step on: a step joins the run before it when its
//   flows are disjoint from those of the whole run (folded flows count as their template).
CompressedTimeline compress_timeline(const Timeline& timeline, uint32_t frame_count,
                                     const CompressOptions& options = {});

}  // namespace meshlog
