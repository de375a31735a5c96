// Based on: Doboš, Mitra, Steed, "3D Timeline" (2014), §5.1 Editing Operations and §5.2 Repeated
// Copying Detection.
//
// Choices where the paper leaves room:
// - Template of a duplicate: the paper takes the group member with the longest lifetime and calls
//   ties arbitrary. We break ties by the nearest member (then the lower flow id): of four equal
//   legs the copy was most likely made from the one beside it, and then its translation is the
//   move the artist made rather than a distance across the model.
// - Two new parts of one group with no older member are both "added": neither existed before, so
//   neither can be the source of a copy.
// - A duplicate's translation relative to its template is only reported when it is beyond
//   epsilon (the paper: "iff there is a difference T").
// - Changes of a matched pair come from compare_parts (registration, surface distance): a move
//   and a turn only from the rigid motion, a size change from the boxes a user sees (the model's
//   axes; turned with the part when it turned), `reshaped` when the surface changed inside the
//   same box. Increase or decrease follows the axes that changed; when some grew and some shrank,
//   the volume, for flat or thin parts the product of the sides that are not negligible.
// - The whole model's transform is found first (fit_model_transform) and every part of that step
//   is compared after it, so parts that only went along with the model report nothing.
// - Instancing: a duplicate is instanced when, after its duplication, it is present at exactly
//   the frames of its template (so it is deleted with it) and has the same operations there: the
//   same polygon deltas, the same ratios of box extents, the same translation vectors. And at
//   least one of those shared operations must change the shape (polycount or size): a copy that is
//   never edited looks exactly like an instance that is never edited, and without shared evidence
//   we do not claim the stronger relation. The duplication template is chosen among equal twins
//   by the rule above; when it does not share the copy's edits, the other twins (up to 63,
//   nearest first) are tried, and the one that does is named as the instanced template.
// - Tolerances use the larger scale of the two frames compared, so deleting a big part does not
//   make every other part look moved.
#include "analysis/detect_operations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "analysis/compare_parts.hpp"
#include "analysis/comparison_memo.hpp"
#include "analysis/fit_model_transform.hpp"
#include "analysis/part_copy.hpp"
#include "analysis/repeated_copies.hpp"
#include "util/parallel.hpp"

namespace meshlog {

namespace {

// A flow's presence after validation: frames ascending and unique, indices in range.
using Presence = std::vector<std::pair<uint32_t, uint32_t>>;

struct Context {
  const std::vector<Keyframe>& frames;
  const AnalysisOptions& options;
  std::vector<Presence> presence;              // [flow index]
  std::vector<std::vector<int32_t>> flow_at;   // [frame][component] -> flow index or -1
  std::vector<uint32_t> ids;                   // [flow index] -> flow id

  const Component& component(uint32_t frame, uint32_t c) const {
    return frames[frame].components[c];
  }
  uint32_t first(size_t flow) const { return presence[flow].front().first; }
  double scale(uint32_t a, uint32_t b) const {
    return std::max(frames[a].scale, frames[b].scale);
  }
  double tolerance(uint32_t a, uint32_t b) const {
    return shape_tolerance(scale(a, b), options.tolerance);
  }
  std::vector<std::optional<Similarity>> model;  // [frame j]: the model's transform from j - 1
};

// Drops entries that point outside the frames, sorts by frame and keeps one component per frame
// and one flow per component (the first flow that claims it): the analysis must not index out of
// range whatever build_flows handed over.
Context validate(const std::vector<Keyframe>& frames, const Timeline& timeline,
                 const AnalysisOptions& options) {
  Context context{frames, options, {}, {}, {}, {}};
  context.flow_at.resize(frames.size());
  for (size_t j = 0; j < frames.size(); ++j) {
    context.flow_at[j].assign(frames[j].components.size(), -1);
  }
  context.presence.resize(timeline.flows.size());
  context.ids.resize(timeline.flows.size());
  for (size_t k = 0; k < timeline.flows.size(); ++k) {
    context.ids[k] = timeline.flows[k].id;
    Presence entries;
    for (auto [frame, c] : timeline.flows[k].components) {
      if (frame >= frames.size() || c >= frames[frame].components.size()) continue;
      entries.emplace_back(frame, c);
    }
    std::stable_sort(entries.begin(), entries.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    Presence& kept = context.presence[k];
    for (auto [frame, c] : entries) {
      if (!kept.empty() && kept.back().first == frame) continue;
      if (context.flow_at[frame][c] >= 0) continue;
      context.flow_at[frame][c] = static_cast<int32_t>(k);
      kept.emplace_back(frame, c);
    }
  }
  return context;
}

bool negligible(double extent, double floor) { return !(extent > floor); }

// +1 grew, -1 shrank, 0 unchanged: the boxes a user sees (see PartComparison::size_*), an axis
// changed when it moved by more than the tolerance. When some axes grew and others shrank, the
// measure of the axes that are not negligible decides (the volume; the area of a flat part, the
// length of a thin one), then the sum of the sides.
int size_change(const Vec3& before, const Vec3& after, double tolerance) {
  int up = 0, down = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const double d = after[axis] - before[axis];
    up += d > tolerance;
    down += d < -tolerance;
  }
  if (up == 0 && down == 0) return 0;
  if (down == 0) return 1;
  if (up == 0) return -1;
  double measure_a = 1, measure_b = 1;
  for (int axis = 0; axis < 3; ++axis) {
    if (negligible(before[axis], tolerance) && negligible(after[axis], tolerance)) continue;
    measure_a *= std::max(before[axis], 0.0);
    measure_b *= std::max(after[axis], 0.0);
  }
  if (measure_a != measure_b) return measure_b > measure_a ? 1 : -1;
  return after.sum() >= before.sum() ? 1 : -1;
}

Event make_event(uint32_t frame, Op op, uint32_t flow, const Vec3& centroid) {
  Event event;
  event.frame = frame;
  event.op = op;
  event.flow = flow;
  event.centroid = centroid;
  return event;
}

// One flow's step (its presence index >= 1), or its deletion (0).
struct Task {
  uint32_t flow;
  uint32_t step;
};

// The model's transform that a flow's step from frame p to frame j is compared after.
Similarity model_between(const Context& context, uint32_t p, uint32_t j) {
  return p + 1 == j && context.model[j] ? *context.model[j] : Similarity{};
}

// The two ends of a flow's step: (frame, component) before and after.
struct StepEnds {
  uint32_t p, cp, j, cj;
};

StepEnds ends_of(const Context& context, const Task& task) {
  const auto [p, cp] = context.presence[task.flow][task.step - 1];
  const auto [j, cj] = context.presence[task.flow][task.step];
  return {p, cp, j, cj};
}

// What compare_parts is given for a step, in the frame of the model's own transform when there
// was one: compare_step and step_memo_key take the same, so a remembered step is found.
struct StepInputs {
  PartSurface before;
  const Component& old_part;
  PartSurface after;
  const Component& new_part;
  CompareOptions options;
  Similarity model;
};

StepInputs inputs_of(const Context& context, const Task& task) {
  const auto [p, cp, j, cj] = ends_of(context, task);
  CompareOptions options;
  options.tolerance = context.tolerance(p, j);
  return {context.frames[p].surface(cp),
          context.component(p, cp),
          context.frames[j].surface(cj),
          context.component(j, cj),
          options,
          model_between(context, p, j)};
}

PartComparison compare_step(const Context& context, const Task& task) {
  const StepInputs in = inputs_of(context, task);
  return compare_parts(in.before, in.old_part, in.after, in.new_part, in.options, in.model);
}

// compare_step's memo key (memo_key).
std::optional<MemoKey> step_memo_key(const Context& context, const Task& task) {
  const StepInputs in = inputs_of(context, task);
  return memo_key(in.before, in.old_part, in.after, in.new_part, in.options, in.model);
}

// The content hash of a step's new surface: the owner of its entries in the memo.
uint64_t new_content(const Context& context, const Task& task) {
  const StepEnds e = ends_of(context, task);
  return context.frames[e.j].surface(e.cj).content;
}

// The key a copy's comparison is remembered under: its compare_parts key, tagged.
MemoKey copy_memo_key(const MemoKey& key) {
  return {key.a ^ 0x636f70792d6f662dull, key.b ^ 0x7477696e2d737465ull};
}

// Changes of one flow's step from their comparison.
void detect_changes(const Context& context, const Task& task, const PartComparison& cmp,
                    std::vector<Event>& events) {
  const auto [p, cp, j, cj] = ends_of(context, task);
  const Component& before = context.component(p, cp);
  const Component& after = context.component(j, cj);
  const uint32_t id = context.ids[task.flow];
  CompareOptions options;
  options.tolerance = context.tolerance(p, j);
  if (cmp.identical) return;

  if (after.polygons != before.polygons) {
    Event event = make_event(j, after.polygons > before.polygons ? Op::polycount_increased
                                                                 : Op::polycount_decreased,
                             id, after.centroid);
    event.polygons = {before.polygons, after.polygons};
    event.same_shape = cmp.same_shape;
    events.push_back(event);
  }
  if (!cmp.same_shape) {
    const int order = size_change(cmp.size_before, cmp.size_after, options.tolerance);
    const Op op = order > 0 ? Op::size_increased : order < 0 ? Op::size_decreased : Op::reshaped;
    Event event = make_event(j, op, id, after.centroid);
    event.size = {cmp.size_before, cmp.size_after};
    event.volume = {cmp.size_before.prod(), cmp.size_after.prod()};
    event.regions = cmp.regions;
    events.push_back(event);
  }
  if (cmp.degrees > 0) {
    Event event = make_event(j, Op::rotated, id, after.centroid);
    event.rotation_axis = cmp.axis;
    event.rotation_degrees = cmp.degrees;
    events.push_back(event);
  }
  // Within the tolerance the motion was snapped to none; what is left is round-off.
  if (cmp.translation.norm() > options.tolerance) {
    Event event = make_event(j, Op::translated, id, after.centroid);
    event.translation = cmp.translation;
    events.push_back(event);
  }
}

// The flow's end, when it ends before the last frame.
void detect_deletion(const Context& context, size_t flow, std::vector<Event>& events) {
  const auto [last, c] = context.presence[flow].back();
  if (last + 1 < context.frames.size()) {
    events.push_back(make_event(last + 1, Op::deleted, context.ids[flow],
                                context.component(last, c).centroid));
  }
}

// The model's own transform of every step (fit_model_transform over the parts present in both
// frames), reported once as model_transformed.
void detect_model_transforms(Context& context, std::vector<Event>& events,
                             const std::vector<std::optional<Similarity>>& models) {
  const size_t n = context.frames.size();
  context.model.assign(n, std::nullopt);
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> pairs(n);
  for (const Presence& at : context.presence) {
    for (size_t i = 1; i < at.size(); ++i) {
      if (at[i - 1].first + 1 == at[i].first) pairs[at[i].first].push_back({at[i - 1].second, at[i].second});
    }
  }
  parallel_for(n > 0 ? n - 1 : 0, [&](size_t k) {
    const size_t j = k + 1;
    context.model[j] = models.size() == n ? models[j]
                                          : fit_model_transform(context.frames[j - 1],
                                                                context.frames[j], pairs[j],
                                                                context.tolerance(j - 1, j));
  });
  for (uint32_t j = 1; j < n; ++j) {
    if (!context.model[j]) continue;
    Event event = make_event(j, Op::model_transformed, 0, Vec3::Zero());
    event.transform = *context.model[j];
    events.push_back(event);
  }
}

// A step (an index into the steps given) that takes the comparison of step `of`, mapped by
// x -> rotation * x + shift, since its two parts are that step's two parts mapped so.
struct StepCopy {
  size_t step = 0;
  size_t of = 0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 shift = Vec3::Zero();
};

// Steps of twins edited alike. A step is a copy of another of the same frames when its old part
// is the other's old part turned by a quarter turn (one of the 24 that keep the model's axes)
// about its centroid and moved onto this one's, and its new part the other's new part mapped
// the same way (CopyTest, within 1% of the tolerance: exports write the coordinates of twins
// with their own rounding, 2.4e-6 apart on the wine rack's bottles). Then its comparison is the
// other's mapped along, to within that 1%, and one registration serves them all. Quarter turns
// only, because they map the boxes a user sees onto such boxes: another turn would change them.
// Only steps whose part changed (an unchanged part costs a sort, not a registration) and that
// the model's own transform does not map. Candidates: the steps of the same pair of frames whose
// parts are in the same groups with the same counts, each tried against the first (at most
// kCopySources) of them that are copies of no other, and only by the turns that map their boxes
// onto each other. They are taken in the order of their old parts' centroids, not of their
// flows, so which twin's comparison serves the others depends on the two versions alone, not on
// the rest of the history read (a window of it numbers the flows otherwise). Steps `known`
// already (remembered from an earlier run) are left out.
constexpr size_t kCopySources = 32;

// The steps that may be copies of each other: runs of two or more keyed alike, each in the order
// of its old parts' centroids (indices into steps).
std::vector<std::vector<size_t>> copy_runs(const Context& context, const std::vector<Task>& tasks,
                                           const std::vector<size_t>& steps,
                                           const std::vector<uint8_t>& known) {
  struct Key {
    uint32_t p, j, group_before, group_after, polygons_before, polygons_after;
    size_t vertices_before, vertices_after;
    auto tie() const {
      return std::tie(p, j, group_before, group_after, polygons_before, polygons_after,
                      vertices_before, vertices_after);
    }
    bool operator<(const Key& o) const { return tie() < o.tie(); }
  };
  struct Keyed {
    Key key;
    Vec3 centroid;  // of the old part
    size_t k;       // index into steps
  };
  std::vector<Keyed> keyed;
  for (size_t k = 0; k < steps.size(); ++k) {
    if (known[k]) continue;
    const auto [p, cp, j, cj] = ends_of(context, tasks[steps[k]]);
    if (!is_identity(model_between(context, p, j))) continue;
    const Component& before = context.component(p, cp);
    const Component& after = context.component(j, cj);
    if (before.hash == after.hash) continue;
    const PartSurface a = context.frames[p].surface(cp), b = context.frames[j].surface(cj);
    if (a.empty() || b.empty()) continue;
    keyed.push_back({{p, j, before.group, after.group, before.polygons, after.polygons,
                      a.positions.size(), b.positions.size()},
                     before.centroid,
                     k});
  }
  std::sort(keyed.begin(), keyed.end(), [](const Keyed& x, const Keyed& y) {
    if (x.key < y.key || y.key < x.key) return x.key < y.key;
    const auto cx = std::tie(x.centroid.x(), x.centroid.y(), x.centroid.z());
    const auto cy = std::tie(y.centroid.x(), y.centroid.y(), y.centroid.z());
    return cx != cy ? cx < cy : x.k < y.k;
  });
  std::vector<std::vector<size_t>> runs;
  for (size_t begin = 0, end; begin < keyed.size(); begin = end) {
    for (end = begin + 1; end < keyed.size() && !(keyed[begin].key < keyed[end].key); ++end) {
    }
    if (end - begin < 2) continue;
    runs.emplace_back();
    for (size_t e = begin; e < end; ++e) runs.back().push_back(keyed[e].k);
  }
  return runs;
}

// The copies among one run's steps, by step.
std::vector<StepCopy> copies_in_run(const Context& context, const std::vector<Task>& tasks,
                                    const std::vector<size_t>& steps,
                                    const std::vector<size_t>& run) {
  std::vector<StepCopy> found;
  struct Source {
    size_t step;  // index into steps
    Vec3 centroid, size_before, size_after;
    CopyTest before, after;
  };
  std::vector<Source> sources;
  for (const size_t k : run) {
    const auto [p, cp, j, cj] = ends_of(context, tasks[steps[k]]);
    const PartSurface a = context.frames[p].surface(cp), b = context.frames[j].surface(cj);
    const Component &before = context.component(p, cp), &after = context.component(j, cj);
    const Vec3 size_before = before.bounds_max - before.bounds_min;
    const Vec3 size_after = after.bounds_max - after.bounds_min;
    const double eps = 0.01 * context.tolerance(p, j);
    auto same_size = [eps](const Eigen::Matrix3d& turn, const Vec3& original, const Vec3& copy) {
      return ((turn.cwiseAbs() * original - copy).cwiseAbs().array() <= 2 * eps).all();
    };
    bool matched = false;
    for (size_t s = 0; s < sources.size() && !matched; ++s) {
      const Source& source = sources[s];
      for (const Eigen::Matrix3d& turn : quarter_turns()) {
        if (!same_size(turn, source.size_before, size_before) ||
            !same_size(turn, source.size_after, size_after))
          continue;
        const Vec3 shift = before.centroid - turn * source.centroid;
        // The new parts first: the wine rack's old bottles are one surface cut into triangles
        // in several ways (each pair needs the costlier test of the surface), while its new
        // ones already differ at their first vertex between classes (9.2 -> 3.7 ms).
        if (source.after.is_copy(b, turn, shift, eps) &&
            source.before.is_copy(a, turn, shift, eps)) {
          found.push_back({k, source.step, turn, shift});
          matched = true;
          break;
        }
      }
    }
    if (!matched && sources.size() < kCopySources)
      sources.push_back({k, before.centroid, size_before, size_after, CopyTest(a), CopyTest(b)});
  }
  return found;
}

// Instancing is also tried against this many other twins of a duplicate's template.
constexpr size_t kMaxTwins = 63;

struct Birth {
  uint32_t component = 0;
  size_t flow = 0;
  int64_t template_flow = -1;  // flow index, -1 when added
  uint32_t template_component = 0;  // the template's component in the same frame
};

// Parts that appear in frame j: added or duplicated, then the rows of repeated copies among each
// group's new duplicates. Returns the template of every duplicate through `templates` and the
// other older members of its group, nearest first, through `twins`.
void detect_births(const Context& context, uint32_t j, std::vector<int64_t>& templates,
                   std::vector<std::vector<size_t>>& twins, std::vector<Event>& events) {
  const Keyframe& frame = context.frames[j];
  const double floor = context.options.epsilon * frame.scale;
  // Members of each group with a flow, grouped by sorting: group ids come from the file's
  // analysis and are not trusted to be small.
  std::vector<std::pair<uint32_t, uint32_t>> by_group;  // (group, component)
  for (uint32_t c = 0; c < frame.components.size(); ++c) {
    if (context.flow_at[j][c] >= 0) by_group.emplace_back(frame.components[c].group, c);
  }
  std::sort(by_group.begin(), by_group.end());

  for (size_t begin = 0; begin < by_group.size();) {
    size_t end = begin;
    while (end < by_group.size() && by_group[end].first == by_group[begin].first) ++end;
    std::vector<uint32_t> members;
    for (size_t m = begin; m < end; ++m) members.push_back(by_group[m].second);
    begin = end;

    auto flow_of = [&](uint32_t c) { return static_cast<size_t>(context.flow_at[j][c]); };
    auto is_old = [&](uint32_t c) { return context.first(flow_of(c)) < j; };
    std::vector<Birth> births;
    for (uint32_t c : members) {
      if (is_old(c)) continue;
      Birth birth{c, flow_of(c), -1, 0};
      const Vec3& here = context.component(j, c).centroid;
      uint32_t best_first = std::numeric_limits<uint32_t>::max();
      double best_distance = std::numeric_limits<double>::infinity();
      for (uint32_t other : members) {
        if (!is_old(other)) continue;
        const size_t candidate = flow_of(other);
        const uint32_t first = context.first(candidate);
        const double distance = (context.component(j, other).centroid - here).norm();
        // Longest lifetime first, then nearest, then the lower id.
        const bool better =
            birth.template_flow < 0 || first < best_first ||
            (first == best_first && distance < best_distance) ||
            (first == best_first && distance == best_distance &&
             context.ids[candidate] < context.ids[static_cast<size_t>(birth.template_flow)]);
        if (better) {
          birth.template_flow = static_cast<int64_t>(candidate);
          birth.template_component = other;
          best_first = first;
          best_distance = distance;
        }
      }
      const uint32_t id = context.ids[birth.flow];
      if (birth.template_flow < 0) {
        events.push_back(make_event(j, Op::added, id, here));
      } else {
        const size_t t = static_cast<size_t>(birth.template_flow);
        templates[birth.flow] = birth.template_flow;
        std::vector<std::pair<double, size_t>> others;
        for (uint32_t other : members) {
          if (!is_old(other) || flow_of(other) == t) continue;
          others.emplace_back((context.component(j, other).centroid - here).norm(),
                              flow_of(other));
        }
        const size_t kept = std::min(others.size(), kMaxTwins);
        std::partial_sort(others.begin(), others.begin() + static_cast<ptrdiff_t>(kept),
                          others.end());
        for (size_t i = 0; i < kept; ++i) twins[birth.flow].push_back(others[i].second);
        Event duplicated = make_event(j, Op::duplicated, id, here);
        duplicated.template_flow = static_cast<int32_t>(context.ids[t]);
        events.push_back(duplicated);
      }
      births.push_back(birth);
    }
    // The translation of a duplicate is measured from its template in this frame.
    for (const Birth& birth : births) {
      if (birth.template_flow < 0) continue;
      const size_t t = static_cast<size_t>(birth.template_flow);
      const Vec3 move = context.component(j, birth.component).centroid -
                        context.component(j, birth.template_component).centroid;
      if (move.norm() > floor) {
        Event event = make_event(j, Op::translated, context.ids[birth.flow],
                                 context.component(j, birth.component).centroid);
        event.translation = move;
        event.template_flow = static_cast<int32_t>(context.ids[t]);
        events.push_back(event);
      }
    }

    const auto duplicates = std::count_if(births.begin(), births.end(),
                                          [](const Birth& b) { return b.template_flow >= 0; });
    if (duplicates < 2) continue;
    std::vector<Vec3> centroids;
    std::vector<char> is_new;  // rows of old members only were copied in an earlier step
    for (uint32_t c : members) {
      centroids.push_back(context.component(j, c).centroid);
      is_new.push_back(is_old(c) ? 0 : 1);
    }
    for (const CopyRow& row :
         repeated_copies(centroids, context.options.sigma * frame.scale, is_new)) {
      // The row's template: its member that existed before (the longest-lived one if several),
      // else its head.
      size_t template_position = 0;
      bool found_old = false;
      for (size_t i = 0; i < row.members.size(); ++i) {
        const uint32_t c = members[row.members[i]];
        if (!is_old(c)) continue;
        if (!found_old ||
            context.first(flow_of(c)) < context.first(flow_of(members[row.members[template_position]]))) {
          template_position = i;
          found_old = true;
        }
      }
      // Copies made from the far end count 1, 2, 3 from it: the step then points away from it.
      const bool from_tail = template_position + 1 == row.members.size();
      const double sign = from_tail ? -1 : 1;
      const size_t t = flow_of(members[row.members[template_position]]);
      for (size_t i = 0; i < row.members.size(); ++i) {
        const uint32_t c = members[row.members[i]];
        // The template is not a copy in its own row, and old members were copied earlier.
        if (i == template_position || is_old(c)) continue;
        Event event = make_event(j, Op::repeated_copy, context.ids[flow_of(c)],
                                 context.component(j, c).centroid);
        event.template_flow = static_cast<int32_t>(context.ids[t]);
        event.step = sign * row.step;
        event.multiple = static_cast<int32_t>(sign * (static_cast<double>(i) -
                                                      static_cast<double>(template_position)));
        events.push_back(event);
      }
    }
  }
}

bool is_birth_op(Op op) {
  return op == Op::added || op == Op::duplicated || op == Op::instanced ||
         op == Op::repeated_copy;
}

bool is_shape_op(Op op) {
  return op == Op::polycount_increased || op == Op::polycount_decreased ||
         op == Op::size_increased || op == Op::size_decreased || op == Op::reshaped;
}

// The box of a size event after over before, per axis; axes negligible in both boxes give 1 (a
// flat part has no thickness to scale).
Vec3 size_ratio(const Event& e, double small) {
  Vec3 ratio = Vec3::Ones();
  for (int axis = 0; axis < 3; ++axis) {
    const double before = e.size[0][axis], after = e.size[1][axis];
    if (negligible(before, small)) {
      ratio[axis] = negligible(after, small) ? 1 : 0;
    } else {
      ratio[axis] = after / before;
    }
  }
  return ratio;
}

bool same_change(const Context& context, const Event& a, const Event& b) {
  if (a.frame != b.frame || a.op != b.op) return false;
  switch (a.op) {
    case Op::polycount_increased:
    case Op::polycount_decreased:
      return static_cast<int64_t>(a.polygons[1]) - a.polygons[0] ==
             static_cast<int64_t>(b.polygons[1]) - b.polygons[0];
    case Op::size_increased:
    case Op::size_decreased: {
      const double small = context.tolerance(a.frame, a.frame);
      const Vec3 ra = size_ratio(a, small);
      const Vec3 rb = size_ratio(b, small);
      for (int axis = 0; axis < 3; ++axis) {
        if (!(std::abs(ra[axis] - rb[axis]) <=
              context.options.size_tolerance * std::max(std::abs(ra[axis]), std::abs(rb[axis]))))
          return false;
      }
      return true;
    }
    case Op::translated: {
      const double floor = context.tolerance(a.frame, a.frame);
      return (a.translation - b.translation).norm() <= floor;
    }
    case Op::rotated:
      return std::abs(a.rotation_degrees - b.rotation_degrees) <= 0.5 &&
             a.rotation_axis.dot(b.rotation_axis) >= std::cos(M_PI / 180);
    default:
      return true;
  }
}

// The operations of a flow after frame `after`, birth operations left out, ordered by frame, op.
std::vector<const Event*> later_ops(const std::vector<Event>& events,
                                    const std::vector<size_t>& indices, uint32_t after) {
  std::vector<const Event*> out;
  for (size_t i : indices) {
    if (events[i].frame > after && !is_birth_op(events[i].op)) out.push_back(&events[i]);
  }
  std::sort(out.begin(), out.end(), [](const Event* a, const Event* b) {
    return a->frame != b->frame ? a->frame < b->frame : a->op < b->op;
  });
  return out;
}

// Whether duplicate d shares its life after its birth with flow t (see the file comment).
bool shares_life(const Context& context, const std::vector<Event>& events,
                 const std::vector<std::vector<size_t>>& by_flow, size_t d, size_t t) {
  const uint32_t born = context.first(d);
  // Present at exactly the same frames from the duplication on: this covers "deleted when its
  // template is" and rules out a copy that skips frames its template does not.
  Presence tail;
  for (const auto& entry : context.presence[t]) {
    if (entry.first >= born) tail.push_back(entry);
  }
  const Presence& own = context.presence[d];
  if (tail.size() != own.size()) return false;
  for (size_t i = 0; i < own.size(); ++i) {
    if (tail[i].first != own[i].first) return false;
  }
  const auto mine = later_ops(events, by_flow[d], born);
  const auto theirs = later_ops(events, by_flow[t], born);
  if (mine.size() != theirs.size()) return false;
  bool evidence = false;
  for (size_t i = 0; i < mine.size(); ++i) {
    if (!same_change(context, *mine[i], *theirs[i])) return false;
    evidence = evidence || is_shape_op(mine[i]->op);
  }
  return evidence;
}

// The template is chosen among equal twins by lifetime and distance; when it does not share the
// copy's later edits, a twin that does is the better guess of where the instance came from, and
// is named as the instanced template (the duplicated event keeps the rule's choice).
void detect_instances(const Context& context, const std::vector<int64_t>& templates,
                      const std::vector<std::vector<size_t>>& twins, std::vector<Event>& events) {
  std::vector<std::vector<size_t>> by_flow(context.presence.size());
  for (size_t i = 0; i < events.size(); ++i) {
    // Event flows are ids; flows[k].id == k + 1 by contract.
    const size_t k = events[i].flow - 1;
    if (k < by_flow.size() && context.ids[k] == events[i].flow) by_flow[k].push_back(i);
  }
  // Flows by the frame and op of each of their shape edits. A twin that shares a duplicate's life
  // has the duplicate's first shape edit, so beyond the nearest kMaxTwins only the flows with
  // that edit are tried: in a group of hundreds of legs the one the copy shares its edits with
  // is seldom among the nearest.
  std::map<std::pair<uint32_t, Op>, std::vector<size_t>> by_shape_edit;
  for (size_t k = 0; k < by_flow.size(); ++k)
    for (size_t i : by_flow[k])
      if (is_shape_op(events[i].op)) by_shape_edit[{events[i].frame, events[i].op}].push_back(k);
  // Flow t's component at `frame`, if it has one.
  auto component_at = [&](size_t t, uint32_t frame) -> std::optional<uint32_t> {
    for (const auto& [f, c] : context.presence[t])
      if (f == frame) return c;
    return std::nullopt;
  };
  std::vector<Event> found;
  for (size_t d = 0; d < templates.size(); ++d) {
    if (templates[d] < 0) continue;
    const uint32_t born = context.first(d);
    const uint32_t own = context.presence[d].front().second;
    std::vector<size_t> sources = {static_cast<size_t>(templates[d])};
    sources.insert(sources.end(), twins[d].begin(), twins[d].end());
    if (twins[d].size() == kMaxTwins) {
      const auto mine = later_ops(events, by_flow[d], born);
      const auto edit =
          std::find_if(mine.begin(), mine.end(), [](const Event* e) { return is_shape_op(e->op); });
      if (edit != mine.end()) {
        const uint32_t group = context.component(born, own).group;
        for (size_t t : by_shape_edit[{(*edit)->frame, (*edit)->op}]) {
          const std::optional<uint32_t> there = component_at(t, born);
          if (t == d || context.first(t) >= born || !there ||
              context.component(born, *there).group != group ||
              std::find(sources.begin(), sources.end(), t) != sources.end())
            continue;
          sources.push_back(t);
        }
      }
    }
    for (size_t t : sources) {
      if (!shares_life(context, events, by_flow, d, t)) continue;
      Event event =
          make_event(born, Op::instanced, context.ids[d], context.component(born, own).centroid);
      event.template_flow = static_cast<int32_t>(context.ids[t]);
      found.push_back(event);
      break;
    }
  }
  events.insert(events.end(), found.begin(), found.end());
}

}  // namespace

void detect_operations(const std::vector<Keyframe>& frames, Timeline& timeline,
                       const AnalysisOptions& options,
                       const std::vector<std::optional<Similarity>>& models) {
  Context context = validate(frames, timeline, options);
  std::vector<Event> events;
  detect_model_transforms(context, events, models);
  std::vector<int64_t> templates(context.presence.size(), -1);
  std::vector<std::vector<size_t>> twins(context.presence.size());
  // Parts of the first frame are where the history starts, not additions.
  for (uint32_t j = 1; j < frames.size(); ++j) detect_births(context, j, templates, twins, events);
  // Every step of every flow (a single-body part's steps too) is compared on its own (the costly
  // part: registration and surface distances), on every core, and its events kept with its
  // task, flow by flow, the flow's deletion after its steps: the events come out in the order
  // one thread would give.
  std::vector<Task> tasks;
  for (size_t k = 0; k < context.presence.size(); ++k) {
    if (context.presence[k].empty()) continue;
    for (size_t i = 1; i < context.presence[k].size(); ++i)
      tasks.push_back({uint32_t(k), uint32_t(i)});
    tasks.push_back({uint32_t(k), 0});
  }
  // Twins edited alike are compared once (see copy_runs): the others take that comparison
  // mapped along. A copy's comparison is remembered in compare_parts' memo under a key of its
  // own (copy_memo_key), so that compare_parts only ever returns what it computed itself, and a
  // run over a history already read neither registers a pair nor looks for copies again.
  // Comparisons are turned into events as soon as they are made, and kept only where a copy
  // needs them: one per step of a big history (24,000 on the generated one) would be megabytes
  // of fresh pages.
  std::vector<size_t> steps;  // the tasks that compare
  for (size_t t = 0; t < tasks.size(); ++t)
    if (tasks[t].step > 0) steps.push_back(t);
  std::vector<std::vector<Event>> changes(tasks.size());
  auto detect = [&](size_t k, const PartComparison& cmp) {
    detect_changes(context, tasks[steps[k]], cmp, changes[steps[k]]);
  };
  std::vector<uint8_t> known(steps.size(), 0);
  ComparisonMemo* memo = active_comparison_memo();
  if (memo) {
    parallel_for(steps.size(), [&](size_t k) {
      const std::optional<MemoKey> key = step_memo_key(context, tasks[steps[k]]);
      if (!key) return;
      std::optional<PartComparison> remembered = memo->find(*key);
      if (!remembered) remembered = memo->find(copy_memo_key(*key));
      if (!remembered) return;
      detect(k, *remembered);
      known[k] = 1;
    });
  }
  // One job: each run of possible copies and every other step. A run's task looks for its
  // copies (on one thread: the wine rack's 24 bottles at 211f742 are one run, beside the other
  // steps' comparisons), then compares its steps that are not copies and maps those comparisons
  // onto the copies, both spread again over the threads that are free by then.
  const std::vector<std::vector<size_t>> runs = copy_runs(context, tasks, steps, known);
  std::vector<uint8_t> in_run(steps.size(), 0);
  for (const std::vector<size_t>& run : runs)
    for (size_t k : run) in_run[k] = 1;
  std::vector<size_t> alone;  // steps to compare in no run
  for (size_t k = 0; k < steps.size(); ++k)
    if (!known[k] && !in_run[k]) alone.push_back(k);
  // Longest first, by the polygons compared (a run: its steps' together): the wine rack's frame
  // redrawn at 211f742, a quarter of the work in one pair, started last and ran 3 ms alone.
  auto cost = [&](size_t k) {
    const auto [p, cp, j, cj] = ends_of(context, tasks[steps[k]]);
    return uint64_t(context.component(p, cp).polygons) + context.component(j, cj).polygons;
  };
  std::vector<std::pair<uint64_t, size_t>> order;  // (cost, job)
  for (size_t r = 0; r < runs.size(); ++r) {
    uint64_t sum = 0;
    for (size_t k : runs[r]) sum += cost(k);
    order.push_back({sum, r});
  }
  for (size_t a = 0; a < alone.size(); ++a) order.push_back({cost(alone[a]), runs.size() + a});
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& x, const auto& y) { return x.first > y.first; });
  parallel_for(order.size(), [&](size_t o) {
    const size_t t = order[o].second;
    if (t >= runs.size()) {
      const size_t k = alone[t - runs.size()];
      detect(k, compare_step(context, tasks[steps[k]]));
      return;
    }
    const std::vector<size_t>& run = runs[t];
    const std::vector<StepCopy> copies = copies_in_run(context, tasks, steps, run);
    std::unordered_set<size_t> copied;                   // steps that take a mapped comparison
    std::unordered_map<size_t, PartComparison> sources;  // by index into steps, filled below
    for (const StepCopy& copy : copies) {
      copied.insert(copy.step);
      sources.emplace(copy.of, PartComparison{});
    }
    parallel_for(run.size(), [&](size_t e) {
      const size_t k = run[e];
      if (copied.count(k)) return;
      PartComparison cmp = compare_step(context, tasks[steps[k]]);
      detect(k, cmp);
      if (auto it = sources.find(k); it != sources.end()) it->second = std::move(cmp);
    });
    parallel_for(copies.size(), [&](size_t i) {
      const StepCopy& copy = copies[i];
      const PartComparison cmp = moved_comparison(sources.at(copy.of), copy.rotation, copy.shift);
      detect(copy.step, cmp);
      if (!memo) return;
      if (const std::optional<MemoKey> key = step_memo_key(context, tasks[steps[copy.step]]))
        memo->insert(copy_memo_key(*key), new_content(context, tasks[steps[copy.step]]), cmp);
    });
  });
  parallel_for(tasks.size(), [&](size_t t) {
    if (tasks[t].step == 0) detect_deletion(context, tasks[t].flow, changes[t]);
  });
  for (const std::vector<Event>& task_events : changes)
    events.insert(events.end(), task_events.begin(), task_events.end());
  detect_instances(context, templates, twins, events);

  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    if (a.frame != b.frame) return a.frame < b.frame;
    if (a.flow != b.flow) return a.flow < b.flow;
    return a.op < b.op;
  });
  timeline.events = std::move(events);
  for (size_t k = 0; k < templates.size(); ++k) {
    if (templates[k] >= 0) {
      timeline.flows[k].group = context.ids[static_cast<size_t>(templates[k])];
    }
  }
}

}  // namespace meshlog
