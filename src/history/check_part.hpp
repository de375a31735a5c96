// check_part: `git meshlog check`'s question for one part — the part of the version under test
// that continues a part of the known-good version (through its flow), and whether it changed
// beyond the allowances: the log's comparison (compare_parts: the registered move and turn, the
// surface distance, the boxes a user sees) with the check's tolerance.
#pragma once

#include <cstdint>
#include <optional>

#include "analysis/compare_parts.hpp"
#include "history/report.hpp"

namespace meshlog {

struct PartCheck {
  // The component of the tested version in the part's flow; nullopt: the part is missing there.
  std::optional<uint32_t> now;
  // The rest only when `now` is set.
  uint64_t polygons_before = 0, polygons_after = 0;
  bool polycount_changed = false;  // by more than the allowed count
  PartComparison comparison;       // the known-good part against `now` (no regions)
  bool moved = false;              // comparison.translation is longer than the tolerance
  bool resized = false;            // not the same shape, and a side of the box changed beyond it

  // Whether the part fails the check: missing, its polygon count changed beyond the allowance,
  // or (not identical) moved beyond the tolerance, turned or not the same shape.
  bool changed() const {
    if (!now) return true;
    if (polycount_changed) return true;
    return !comparison.identical && (moved || comparison.degrees > 0 || !comparison.same_shape);
  }
};

// report: analysed (analyze_report) with two keyframes, the known-good version first.
// component: a part of keyframes[0]. tolerance: the allowed move, turn and surface change,
// relative to the known-good model's size (shape_tolerance). polygons: the allowed change of the
// polygon count.
PartCheck check_part(const Report& report, uint32_t component, double tolerance,
                     uint64_t polygons);

}  // namespace meshlog
