#include "history/check_part.hpp"

#include <cassert>

namespace meshlog {

PartCheck check_part(const Report& report, uint32_t component, double tolerance,
                     uint64_t polygons) {
  assert(report.keyframes.size() == 2 && component < report.keyframes[0].components.size());
  const Timeline& t = report.timeline;
  const Keyframe& kg = report.keyframes[0];
  const Keyframe& kt = report.keyframes[1];
  PartCheck check;
  uint32_t flow = t.flow_of[0][component];
  for (const auto& [frame, c] : t.flows[flow - 1].components)
    if (frame == 1) check.now = c;
  if (!check.now) return check;
  const Component& a = kg.components[component];
  const Component& b = kt.components[*check.now];
  check.polygons_before = a.polygons;
  check.polygons_after = b.polygons;
  uint64_t dp = a.polygons > b.polygons ? a.polygons - b.polygons : b.polygons - a.polygons;
  check.polycount_changed = dp > polygons;
  CompareOptions options;
  options.tolerance = shape_tolerance(kg.scale, tolerance);
  options.regions = false;
  options.exact_distance = true;  // "surface off by up to ..."
  check.comparison =
      compare_parts(kg.surface(component), a, kt.surface(*check.now), b, options);
  const PartComparison& cmp = check.comparison;
  if (cmp.identical) return check;
  check.moved = cmp.translation.norm() > options.tolerance;
  check.resized = !cmp.same_shape &&
                  (cmp.size_after - cmp.size_before).cwiseAbs().maxCoeff() > options.tolerance;
  return check;
}

}  // namespace meshlog
