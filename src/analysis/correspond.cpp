// Based on: Doboš, Mitra, Steed 2014, "3D Timeline", §4.1 "Correspondence estimation" (eqs. 2–4)
// and "Correspondence propagation": greedy one-to-one assignment from frame i to frame i-1, the
// group majority vote of Fig. 4 step 3, frame skipping, pairs processed from the last to the
// first. Ours on top of it: an aligned mode that tells mirror-symmetric twins apart, a spatial
// index instead of the full affinity matrix, and a cheap path for unchanged parts.
#include "analysis/correspond.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <tuple>

#include "analysis/box_overlap.hpp"
#include "analysis/compare_parts.hpp"
#include "analysis/descriptor_errors.hpp"
#include "analysis/fit_model_transform.hpp"
#include "analysis/frames_aligned.hpp"
#include "analysis/match_memo.hpp"
#include "analysis/self_similarity_groups.hpp"
#include "util/kd_tree.hpp"
#include "util/parallel.hpp"

namespace meshlog {

namespace {

// Candidates per part and direction. Both frames query each other, so a part whose best match
// is crowded out of one side's list still meets it from the other side; leftovers get another
// round on a fresh index.
constexpr uint32_t kNearest = 8;
constexpr int kMaxRounds = 8;
// Coincident candidates looked at when a hidden part rejoins its flow.
constexpr uint32_t kTwinLimit = 32;
// Acceptance threshold of a pair, as fractions (see acceptance()): a part may move by a quarter
// of the model size, and its box diagonal may change by 60% of the larger one (a 2.5× resize),
// before it stops being the same part. The shape allowance grows with the part's own size, so a
// large part may be resized a lot while a small part far away is never taken for another one.
constexpr double kMoveAllowance = 0.25;
constexpr double kResizeAllowance = 0.6;

double safe_scale(double scale) {
  return std::isfinite(scale) && scale > 0 ? scale : 0;
}

bool finite(const Component& c) {
  return c.extents.allFinite() && c.centroid.allFinite();
}

Vec3 parent_centroid(const Keyframe& frame, uint32_t c) {
  const int32_t p = frame.components[c].parent;
  // Roots (and broken parent indices) measure from the origin, as the paper's roots do.
  if (p < 0 || static_cast<size_t>(p) >= frame.components.size() || static_cast<uint32_t>(p) == c) {
    return Vec3::Zero();
  }
  return frame.components[static_cast<uint32_t>(p)].centroid;
}

// v̄ - v̄_P of every component of a frame, computed once per frame pair.
std::vector<Vec3> offsets_to_parent(const Keyframe& frame) {
  std::vector<Vec3> offsets(frame.components.size());
  for (uint32_t c = 0; c < offsets.size(); ++c) {
    offsets[c] = frame.components[c].centroid - parent_centroid(frame, c);
  }
  return offsets;
}

// The two frames being matched: `cur` is frame i, `prev` frame i-1.
struct FramePair {
  const Keyframe& cur;
  const Keyframe& prev;
  double scale;  // the larger frame scale, so errors are relative; 1 when both frames are points
  bool aligned;  // frames_aligned(): absolute positions are comparable
  double alpha;  // eq. 4 weight, clamped to [0, 1]
  double epsilon;
  std::vector<Vec3> cur_offset;   // offsets_to_parent(cur)
  std::vector<Vec3> prev_offset;  // offsets_to_parent(prev)
  // [cur component]: a translated copy of an old part that stayed (copies_of_old)
  std::vector<uint8_t> copied;

  const std::vector<Vec3>& offsets(const Keyframe& frame) const {
    return &frame == &cur ? cur_offset : prev_offset;
  }
};

// S of eq. 4 over the pair's scale (descriptor_errors). E_L in aligned mode is the mean of the
// offset-to-parent error and the absolute error: both are vectors, so a twin on the other side of
// the table is far, unlike with eq. 3. The mean (rather than the max) forgives a part whose
// parent moved or changed while it stayed put, and a part carried along with its moved parent,
// at half the cost instead of the full distance. Otherwise E_L is the paper's eq. 3, which
// survives a rotation of the whole model.
double affinity(const FramePair& pair, uint32_t c, uint32_t p) {
  const Component& a = pair.cur.components[c];
  const Component& b = pair.prev.components[p];
  const double location =
      pair.aligned
          ? location_error_aligned(pair.cur_offset[c], pair.prev_offset[p], a.centroid, b.centroid)
          : location_error(pair.cur_offset[c], pair.prev_offset[p]);
  return meshlog::affinity(shape_error(a, b), location, pair.alpha, pair.scale);
}

double acceptance(const FramePair& pair, uint32_t c, uint32_t p) {
  return meshlog::acceptance(pair.cur.components[c], pair.prev.components[p], pair.alpha,
                             pair.scale, kMoveAllowance, kResizeAllowance);
}

double search_radius(const FramePair& pair, const Component& c) {
  return meshlog::search_radius(c, pair.alpha, pair.scale, kMoveAllowance, kResizeAllowance);
}

constexpr uint32_t point_dimension(bool aligned) {
  return aligned ? 6 : 4;
}

MatchPoint point_of(const FramePair& pair, const Keyframe& frame, uint32_t c) {
  return match_point(frame.components[c], pair.offsets(frame)[c], pair.aligned, pair.alpha,
                     pair.scale);
}

KdTree index_of(const FramePair& pair, const Keyframe& frame, std::span<const uint32_t> parts) {
  std::vector<double> coordinates;
  coordinates.reserve(parts.size() * point_dimension(pair.aligned));
  for (uint32_t c : parts) {
    const MatchPoint point = point_of(pair, frame, c);
    coordinates.insert(coordinates.end(), point.values.begin(), point.values.begin() + point.size);
  }
  return KdTree(std::move(coordinates), point_dimension(pair.aligned));
}

// The current assignment of one frame pair, both ways.
struct Assignment {
  std::vector<int32_t> prev_of;  // [cur component] -> prev component or -1
  std::vector<int32_t> cur_of;   // [prev component] -> cur component or -1
  std::vector<uint8_t> fixed;    // [cur component] matched as unchanged: exempt from the vote

  void link(uint32_t c, uint32_t p) {
    prev_of[c] = static_cast<int32_t>(p);
    cur_of[p] = static_cast<int32_t>(c);
  }
};

struct Candidate {
  double s;
  uint32_t cur;
  uint32_t prev;
  auto operator<=>(const Candidate&) const = default;
};

// Beyond the paper: a pair that both moved and changed its proportions is two parts, one deleted
// and one added, not one edited part. Proportions are what a uniform resize, a refinement or a
// move keep: the box's aspect (extents over their norm) and how much of its box the surface fills
// (area over the squared box diagonal). The paper's S alone accepts any such pair within its
// threshold, so a part deleted while another is added nearby read as "moved, resized, refined".
// A part that stays in place may change its proportions freely (a stretch, a remodel).
constexpr double kStayedPut = 0.01;  // of the model size: below this the part did not move
constexpr double kSameAspect = 0.1;  // norm of the difference of the unit extent vectors
constexpr double kSameFill = 0.15;   // |log| of the ratio of the area fill factors

bool same_proportions(const Component& a, const Component& b) {
  const double na = a.extents.norm(), nb = b.extents.norm();
  if (!(na > 0) || !(nb > 0)) return na == nb;
  if ((a.extents / na - b.extents / nb).norm() > kSameAspect) return false;
  if (!(a.area > 0) || !(b.area > 0)) return a.area == b.area;
  return std::abs(std::log(a.area / (na * na)) - std::log(b.area / (nb * nb))) <= kSameFill;
}

// box_overlap of two parts' boxes (0 for parts without bounds, i.e. built from descriptors).
double parts_overlap(const Component& a, const Component& b) {
  return box_overlap(a.bounds_min, a.bounds_max, b.bounds_min, b.bounds_max, 0).value_or(0);
}

// A part that grew or was remodelled on one side shifts its centroid without moving: when most of
// the smaller box lies inside the larger one, the pair is the same part edited in place.
constexpr double kSamePlace = 0.5;

// Neither the PCA box nor the axis-aligned box within 1% of the part's size: not the same part
// moved or turned, whatever float noise does to a PCA box.
bool clearly_other_shape(const Component& a, const Component& b) {
  constexpr double kOtherShape = 0.01;
  const double size = std::max(a.extents.norm(), b.extents.norm());
  const Vec3 box_a = a.bounds_max - a.bounds_min, box_b = b.bounds_max - b.bounds_min;
  return (a.extents - b.extents).norm() > kOtherShape * size &&
         (box_a - box_b).norm() > kOtherShape * size;
}

// A part that is a translated copy of an old part still there unchanged is a duplicate of it,
// not a moved edit of an old part of another shape: a part deleted while a twin of another was
// pasted nearby read as "moved and shrank" when the two had the same proportions. A shape no old
// part had (four legs shortened alike), or a twin that moved (its old place is empty), is free
// to continue any part.
bool plausible_edit(const FramePair& pair, uint32_t c, uint32_t p) {
  const Component& a = pair.cur.components[c];
  const Component& b = pair.prev.components[p];
  const double moved = pair.aligned
                           ? (a.centroid - b.centroid).norm()
                           : std::abs(pair.cur_offset[c].norm() - pair.prev_offset[p].norm());
  if (moved <= kStayedPut * pair.scale) return true;
  if (pair.copied[c] && clearly_other_shape(a, b)) return false;
  return same_proportions(a, b) || (pair.aligned && parts_overlap(a, b) >= kSamePlace);
}

void add_candidate(const FramePair& pair, uint32_t c, uint32_t p, std::vector<Candidate>& out) {
  const double s = affinity(pair, c, p);
  if (std::isfinite(s) && s <= acceptance(pair, c, p) && plausible_edit(pair, c, p))
    out.push_back({s, c, p});
}

// Greedy one-to-one assignment (§4.1): lowest S first, ties by component indices so the result
// does not depend on the order candidates were found in. Returns how many pairs were taken.
uint32_t assign_greedily(std::vector<Candidate>& candidates, Assignment& assignment) {
  std::sort(candidates.begin(), candidates.end());
  uint32_t taken = 0;
  for (const Candidate& candidate : candidates) {
    if (assignment.prev_of[candidate.cur] >= 0 || assignment.cur_of[candidate.prev] >= 0) continue;
    assignment.link(candidate.cur, candidate.prev);
    ++taken;
  }
  return taken;
}

// Unchanged parts, the bulk of a real history, are paired before any search: the same box and
// centroid to the bit and the same polygon count. Equal descriptors pair in index order, which
// is as good as any order for parts nobody can tell apart.
using ExactKey = std::array<double, 7>;

// Box, centroid and polygon count to the bit: equal keys are an unchanged part.
ExactKey exact_key(const Component& part) {
  // + 0.0 turns -0.0 into 0.0, which compares equal but should also sort equal.
  return {part.extents.x() + 0.0,
          part.extents.y() + 0.0,
          part.extents.z() + 0.0,
          part.centroid.x() + 0.0,
          part.centroid.y() + 0.0,
          part.centroid.z() + 0.0,
          static_cast<double>(part.polygons)};
}

void match_identical(const FramePair& pair, Assignment& assignment) {
  using Key = std::tuple<ExactKey, uint32_t>;
  auto keys_of = [](const Keyframe& frame) {
    std::vector<Key> keys;
    keys.reserve(frame.components.size());
    for (uint32_t c = 0; c < frame.components.size(); ++c) {
      const Component& part = frame.components[c];
      if (!finite(part)) continue;
      keys.push_back({exact_key(part), c});
    }
    std::sort(keys.begin(), keys.end());
    return keys;
  };
  const std::vector<Key> cur = keys_of(pair.cur);
  const std::vector<Key> prev = keys_of(pair.prev);
  size_t i = 0, j = 0;
  while (i < cur.size() && j < prev.size()) {
    const auto& [a, c] = cur[i];
    const auto& [b, p] = prev[j];
    if (a < b) {
      ++i;
    } else if (b < a) {
      ++j;
    } else {
      assignment.link(c, p);
      assignment.fixed[c] = 1;
      ++i;
      ++j;
    }
  }
}

// Minimum-cost perfect assignment of a square cost matrix (Hungarian method, O(n^3)); returns
// the column of every row.
std::vector<int> assign_optimally(const std::vector<std::vector<double>>& cost) {
  const int n = static_cast<int>(cost.size());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<int> p(n + 1, 0), way(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<char> used(n + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = cost[i0 - 1][j - 1] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  std::vector<int> column(n, -1);
  for (int j = 1; j <= n; ++j) {
    if (p[j] > 0) column[p[j] - 1] = j - 1;
  }
  return column;
}

// Twins by least total motion (issue 7, item 6). The greedy pass decides which parts continue;
// among the pairs it made between parts of one shape (self_similar across the frames), which twin
// continues into which is then re-decided by an optimal assignment of the least total centroid
// motion, over each connected set of same-shape pairs: one moved twin of four is one move, not a
// chain of swaps, and a twin turned in place stays itself (turning costs nothing). Only a
// permutation: no pair is made or broken, so a twin that was resized, and left its shape, keeps
// the partner the greedy pass gave it. Sets of more than kMaxTwinSet pairs keep the greedy choice.
// Aligned frames only: across a model transform, absolute positions do not compare.
constexpr size_t kMaxTwinSet = 64;

void reassign_twins(const FramePair& pair, Assignment& assignment) {
  if (!pair.aligned) return;
  const double tolerance = pair.epsilon * pair.scale;
  std::vector<std::pair<uint32_t, uint32_t>> twins;  // (prev, cur) of same shape
  for (uint32_t c = 0; c < assignment.prev_of.size(); ++c) {
    const int32_t p = assignment.prev_of[c];
    if (p < 0) continue;
    if (self_similar(pair.cur.components[c], pair.prev.components[uint32_t(p)], tolerance))
      twins.push_back({uint32_t(p), c});
  }
  if (twins.size() < 2) return;
  // Sets: pairs whose parts are all of one shape, found by sorting on the prev part's group (a
  // self-similarity group of the frame) and checking across.
  std::stable_sort(twins.begin(), twins.end(), [&](const auto& x, const auto& y) {
    return pair.prev.components[x.first].group < pair.prev.components[y.first].group;
  });
  for (size_t begin = 0; begin < twins.size();) {
    const uint32_t group = pair.prev.components[twins[begin].first].group;
    size_t end = begin;
    while (end < twins.size() && pair.prev.components[twins[end].first].group == group) ++end;
    const size_t n = end - begin;
    if (n >= 2 && n <= kMaxTwinSet) {
      const double none = 1e300;
      std::vector<std::vector<double>> cost(n, std::vector<double>(n, none));
      for (size_t r = 0; r < n; ++r) {
        const Component& b = pair.prev.components[twins[begin + r].first];
        for (size_t k = 0; k < n; ++k) {
          const Component& a = pair.cur.components[twins[begin + k].second];
          if (self_similar(a, b, tolerance)) cost[r][k] = (a.centroid - b.centroid).norm();
        }
      }
      const std::vector<int> column = assign_optimally(cost);
      double before = 0, after = 0;
      for (size_t r = 0; r < n; ++r) {
        before += cost[r][r];
        after += column[r] >= 0 ? cost[r][size_t(column[r])] : none;
      }
      if (after < before) {
        for (size_t r = 0; r < n; ++r) {
          if (column[r] < 0) continue;
          const uint32_t p = twins[begin + r].first, c = twins[begin + size_t(column[r])].second;
          assignment.prev_of[c] = int32_t(p);
          assignment.cur_of[p] = int32_t(c);
        }
      }
    }
    begin = end;
  }
}

std::vector<uint32_t> unmatched(const std::vector<int32_t>& partner_of) {
  std::vector<uint32_t> parts;
  for (uint32_t c = 0; c < partner_of.size(); ++c) {
    if (partner_of[c] < 0) parts.push_back(c);
  }
  return parts;
}

// Nearly unchanged parts (export round-off): the only partner within epsilon in the index, and
// the same the other way round, with the same polygon count. `cur`, `prev`: the free parts the
// indexes were built over.
void match_unique_twins(const FramePair& pair, std::span<const uint32_t> cur,
                        std::span<const uint32_t> prev, const KdTree& cur_index,
                        const KdTree& prev_index, Assignment& assignment) {
  for (uint32_t c : cur) {
    if (!finite(pair.cur.components[c])) continue;
    const std::vector<Neighbor> there =
        prev_index.within(point_of(pair, pair.cur, c), pair.epsilon, 2);
    if (there.size() != 1) continue;
    const uint32_t p = prev[there[0].index];
    if (pair.prev.components[p].polygons != pair.cur.components[c].polygons) continue;
    const std::vector<Neighbor> back =
        cur_index.within(point_of(pair, pair.prev, p), pair.epsilon, 2);
    if (back.size() != 1 || cur[back[0].index] != c) continue;
    assignment.link(c, p);
    assignment.fixed[c] = 1;
  }
}

// The search-based greedy assignment of everything still free, in rounds: each round indexes
// the free parts of both frames afresh, so parts whose candidate lists were used up by others
// meet the remaining ones. Stops when a round takes nothing. The first round's indexes also
// serve match_unique_twins.
void match_nearest(const FramePair& pair, Assignment& assignment) {
  for (int round = 0; round < kMaxRounds; ++round) {
    const std::vector<uint32_t> cur = unmatched(assignment.prev_of);
    const std::vector<uint32_t> prev = unmatched(assignment.cur_of);
    if (cur.empty() || prev.empty()) return;
    const KdTree cur_index = index_of(pair, pair.cur, cur);
    const KdTree prev_index = index_of(pair, pair.prev, prev);
    if (round == 0) match_unique_twins(pair, cur, prev, cur_index, prev_index, assignment);
    std::vector<Candidate> candidates;
    candidates.reserve(2 * kNearest * std::min(cur.size(), prev.size()));
    for (uint32_t c : cur) {
      if (assignment.prev_of[c] >= 0) continue;
      const double radius = search_radius(pair, pair.cur.components[c]);
      for (const Neighbor& n : prev_index.nearest(point_of(pair, pair.cur, c), kNearest, radius)) {
        if (assignment.cur_of[prev[n.index]] < 0) add_candidate(pair, c, prev[n.index], candidates);
      }
    }
    for (uint32_t p : prev) {
      if (assignment.cur_of[p] >= 0) continue;
      const double radius = search_radius(pair, pair.prev.components[p]);
      for (const Neighbor& n : cur_index.nearest(point_of(pair, pair.prev, p), kNearest, radius)) {
        if (assignment.prev_of[cur[n.index]] < 0) add_candidate(pair, cur[n.index], p, candidates);
      }
    }
    if (assign_greedily(candidates, assignment) == 0) return;
  }
}

// Indices of a frame's components sorted by (group, index): each group is one run.
std::vector<uint32_t> by_group(const Keyframe& frame) {
  std::vector<uint32_t> order(frame.components.size());
  for (uint32_t c = 0; c < order.size(); ++c) order[c] = c;
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return std::pair(frame.components[a].group, a) < std::pair(frame.components[b].group, b);
  });
  return order;
}

// Fig. 4 step 3: the members of a self-similarity group G' of frame i-1 should all continue into
// one group G of frame i. G is the group of a strict majority of the matched members of G' (more
// than half; a tie names no winner), and only groups of at least 3 members vote: with two, one
// stray is as likely right as wrong. Members matched from another group (unless the match was an
// unchanged part: exact evidence beats a vote) are re-matched greedily by S to the free members of
// G, within the usual acceptance threshold; an outlier that finds no free member keeps its match.
void enforce_group_votes(const FramePair& pair, Assignment& assignment) {
  const std::vector<uint32_t> prev_order = by_group(pair.prev);
  const std::vector<uint32_t> cur_order = by_group(pair.cur);
  auto group_of_cur = [&](uint32_t c) { return pair.cur.components[c].group; };
  for (size_t begin = 0; begin < prev_order.size();) {
    const uint32_t group = pair.prev.components[prev_order[begin]].group;
    size_t end = begin;
    while (end < prev_order.size() && pair.prev.components[prev_order[end]].group == group) ++end;
    const std::span<const uint32_t> members(prev_order.data() + begin, end - begin);
    begin = end;
    if (members.size() < 3) continue;

    std::vector<uint32_t> votes;
    for (uint32_t p : members) {
      if (assignment.cur_of[p] >= 0) votes.push_back(group_of_cur(assignment.cur_of[p]));
    }
    std::sort(votes.begin(), votes.end());
    uint32_t winner = 0;
    size_t best = 0;
    for (size_t i = 0; i < votes.size();) {
      size_t j = i;
      while (j < votes.size() && votes[j] == votes[i]) ++j;
      if (j - i > best) {
        best = j - i;
        winner = votes[i];
      }
      i = j;
    }
    if (2 * best <= votes.size()) continue;

    std::vector<uint32_t> outliers;
    for (uint32_t p : members) {
      const int32_t c = assignment.cur_of[p];
      if (c >= 0 && group_of_cur(c) != winner && !assignment.fixed[c]) outliers.push_back(p);
    }
    if (outliers.empty()) continue;

    std::vector<uint32_t> free;
    auto first = std::partition_point(cur_order.begin(), cur_order.end(),
                                      [&](uint32_t c) { return group_of_cur(c) < winner; });
    for (auto it = first; it != cur_order.end() && group_of_cur(*it) == winner; ++it) {
      if (assignment.prev_of[*it] < 0) free.push_back(*it);
    }
    // Without a free member of G, an outlier keeps its match: a member that was resized or
    // refined has legitimately left its group, and undoing its match would report the part as
    // deleted and added.
    if (free.empty()) continue;
    const KdTree free_index = index_of(pair, pair.cur, free);
    std::vector<Candidate> candidates;
    for (uint32_t p : outliers) {
      const double radius = search_radius(pair, pair.prev.components[p]);
      for (const Neighbor& n : free_index.nearest(point_of(pair, pair.prev, p), kNearest, radius)) {
        add_candidate(pair, free[n.index], p, candidates);
      }
    }
    // Greedy by S: an outlier moves to a free member of G, and the part it leaves becomes free.
    std::sort(candidates.begin(), candidates.end());
    std::vector<uint8_t> moved(pair.prev.components.size(), 0);
    for (const Candidate& cand : candidates) {
      if (moved[cand.prev] || assignment.prev_of[cand.cur] >= 0) continue;
      assignment.prev_of[static_cast<uint32_t>(assignment.cur_of[cand.prev])] = -1;
      assignment.link(cand.cur, cand.prev);
      moved[cand.prev] = 1;
    }
  }
}

// A part that would be "added" (unmatched, and no other part of its shape in its frame continues
// an old one, which would make it a duplicate) while it is an exact translated copy of an old part
// (the same box and the same place of its centroid in it) that the greedy pass gave to a part of
// another shape nearby: the old part moved, as it is, up to twice the usual allowance away, and the
// part of another shape is the new one. Only translated copies: print plates and assemblies lay
// twins out turned against each other, so a turned twin far away is the other twin, not this one
// moved, and an edit in place is kept where every part has one.
constexpr double kTwinMoveAllowance = 2 * kMoveAllowance;

bool translated_twin(const Component& a, const Component& b, double tolerance) {
  const Vec3 size_a = a.bounds_max - a.bounds_min, size_b = b.bounds_max - b.bounds_min;
  return (size_a - size_b).norm() <= tolerance &&
         ((a.centroid - a.bounds_min) - (b.centroid - b.bounds_min)).norm() <= tolerance;
}

// The parts of one frame that pass a filter, indexed by their PCA extents, so that an old part's
// translated twins (the same polygon count, self_similar and translated_twin) are found without
// a pass over all of them.
class TwinIndex {
 public:
  template <class Keep>
  TwinIndex(const Keyframe& frame, Keep keep) : frame_(frame) {
    std::vector<double> coordinates;
    for (uint32_t p = 0; p < frame.components.size(); ++p) {
      const Component& b = frame.components[p];
      if (!finite(b) || !keep(p)) continue;
      parts_.push_back(p);
      coordinates.insert(coordinates.end(), {b.extents.x(), b.extents.y(), b.extents.z()});
    }
    tree_ = KdTree(std::move(coordinates), 3);
  }
  bool empty() const { return parts_.empty(); }

  // The indexed parts that are translated twins of `a`, nearest in extents first, from at most
  // `limit` candidates.
  std::vector<uint32_t> twins_of(const Component& a, double tolerance, uint32_t limit) const {
    std::vector<uint32_t> out;
    const double query[3] = {a.extents.x(), a.extents.y(), a.extents.z()};
    // self_similar's own relative tolerance, and a hair more for rounding.
    const double radius = 1.001 * std::max(tolerance, 1e-4 * a.extents.norm());
    for (const Neighbor& n : tree_.within(query, radius, limit)) {
      const uint32_t p = parts_[n.index];
      const Component& b = frame_.components[p];
      if (b.polygons == a.polygons && self_similar(a, b, tolerance) &&
          translated_twin(a, b, tolerance))
        out.push_back(p);
    }
    return out;
  }

 private:
  const Keyframe& frame_;
  std::vector<uint32_t> parts_;
  KdTree tree_;
};

// See kTwinMoveAllowance. Runs after the greedy pass and the group vote.
void rescue_moved_twins(const FramePair& pair, Assignment& assignment) {
  if (!pair.aligned) return;
  const double tolerance = pair.epsilon * pair.scale;
  const double allowance = kTwinMoveAllowance * pair.scale;
  const TwinIndex old(pair.prev, [](uint32_t) { return true; });
  if (old.empty()) return;
  // Groups of the current frame with a member that continues an old part: a new member of such a
  // group is a duplicate of it.
  std::vector<uint32_t> continuing;
  for (uint32_t c = 0; c < assignment.prev_of.size(); ++c)
    if (assignment.prev_of[c] >= 0) continuing.push_back(pair.cur.components[c].group);
  std::sort(continuing.begin(), continuing.end());
  for (uint32_t c = 0; c < assignment.prev_of.size(); ++c) {
    if (assignment.prev_of[c] >= 0) continue;
    const Component& a = pair.cur.components[c];
    if (!finite(a) || std::binary_search(continuing.begin(), continuing.end(), a.group)) continue;
    int64_t best = -1;
    double best_distance = allowance;
    for (const uint32_t p : old.twins_of(a, tolerance, kTwinLimit * 2)) {
      const Component& b = pair.prev.components[p];
      const int32_t other = assignment.cur_of[p];
      if (other >= 0 && self_similar(pair.cur.components[uint32_t(other)], b, tolerance)) continue;
      const double distance = (a.centroid - b.centroid).norm();
      if (distance <= best_distance) {
        best = p;
        best_distance = distance;
      }
    }
    if (best < 0) continue;
    const int32_t other = assignment.cur_of[uint32_t(best)];
    if (other >= 0) assignment.prev_of[uint32_t(other)] = -1;
    assignment.link(c, uint32_t(best));
  }
}

// A part scaled alike on every axis and moved, further than S allows for its change of size:
// by S a new part and its old self deleted. Among the parts still unmatched after every pass, a
// new one with the same polygon count and proportions (same_proportions) as an old one, at
// most 4 times larger or smaller, continues it, nearest pairs first: within kMoveAllowance of
// the model size when it kept its size, within twice its size when it was resized. Not a copy
// of a part still there (FramePair::copied), and aligned mode only, where distances compare.
void rescue_scaled_parts(const FramePair& pair, Assignment& assignment) {
  if (!pair.aligned) return;
  constexpr double kMaxScale = 4;
  constexpr double kSameSize = 0.05;  // |log| of the size ratio
  std::vector<uint32_t> prev;
  std::vector<double> coordinates;  // unit extents: the proportions' first test
  for (uint32_t p = 0; p < assignment.cur_of.size(); ++p) {
    const Component& b = pair.prev.components[p];
    if (assignment.cur_of[p] >= 0 || !finite(b) || !(b.extents.norm() > 0)) continue;
    prev.push_back(p);
    const Vec3 unit = b.extents / b.extents.norm();
    coordinates.insert(coordinates.end(), {unit.x(), unit.y(), unit.z()});
  }
  if (prev.empty()) return;
  const KdTree aspects(std::move(coordinates), 3);
  std::vector<std::tuple<double, uint32_t, uint32_t>> candidates;  // (distance, cur, prev)
  for (uint32_t c = 0; c < assignment.prev_of.size(); ++c) {
    const Component& a = pair.cur.components[c];
    if (assignment.prev_of[c] >= 0 || pair.copied[c] || !finite(a) || !(a.extents.norm() > 0))
      continue;
    const Vec3 unit = a.extents / a.extents.norm();
    const double query[3] = {unit.x(), unit.y(), unit.z()};
    for (const Neighbor& n : aspects.within(query, kSameAspect, kTwinLimit)) {
      const uint32_t p = prev[n.index];
      const Component& b = pair.prev.components[p];
      const double ratio = a.extents.norm() / b.extents.norm();
      const double distance = (a.centroid - b.centroid).norm();
      // A part that kept its size may have gone anywhere within the allowance; one that was
      // resized too, only as far as twice its size: resized parts of a kind are many.
      const double reach = std::abs(std::log(ratio)) < kSameSize
                               ? kMoveAllowance * pair.scale
                               : 2 * std::max(a.extents.norm(), b.extents.norm());
      if (a.polygons != b.polygons || ratio > kMaxScale || ratio < 1 / kMaxScale ||
          distance > reach || !same_proportions(a, b))
        continue;
      candidates.emplace_back(distance, c, p);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  for (const auto& [distance, c, p] : candidates) {
    if (assignment.prev_of[c] >= 0 || assignment.cur_of[p] >= 0) continue;
    assignment.link(c, p);
  }
}

// FramePair::copied: for each part of `cur`, whether it is a translated copy (translated_twin,
// the same polygon count) of a part of `prev` that continues unchanged (the same exact_key) into
// `cur`. Only in aligned mode, where "unchanged" means in place. Parts `fixed` by match_identical
// are not looked at (0): they stay matched through every later pass, which asks only about
// unmatched parts, and they are most parts of a history.
std::vector<uint8_t> copies_of_old(const Keyframe& cur, const Keyframe& prev, bool aligned,
                                   double tolerance, const std::vector<uint8_t>& fixed) {
  std::vector<uint8_t> out(cur.components.size(), 0);
  if (!aligned || std::find(fixed.begin(), fixed.end(), 0) == fixed.end()) return out;
  std::vector<ExactKey> stayed;
  for (const Component& a : cur.components)
    if (finite(a)) stayed.push_back(exact_key(a));
  std::sort(stayed.begin(), stayed.end());
  const TwinIndex old(prev, [&](uint32_t p) {
    return std::binary_search(stayed.begin(), stayed.end(), exact_key(prev.components[p]));
  });
  if (old.empty()) return out;
  for (uint32_t c = 0; c < cur.components.size(); ++c) {
    const Component& a = cur.components[c];
    if (fixed[c] || !finite(a)) continue;
    for (const uint32_t p : old.twins_of(a, tolerance, kTwinLimit)) {
      if (exact_key(a) != exact_key(prev.components[p])) {
        out[c] = 1;
        break;
      }
    }
  }
  return out;
}

// The pair `cur`, `prev` in the given mode; FramePair::copied left empty.
FramePair frame_pair(const Keyframe& cur, const Keyframe& prev, bool aligned, double alpha,
                     double epsilon) {
  const double larger = std::max(safe_scale(cur.scale), safe_scale(prev.scale));
  // Both frames degenerate to a point: any unit will do, every shape error is 0 anyway.
  return FramePair{.cur = cur,
                   .prev = prev,
                   .scale = larger > 0 ? larger : 1.0,
                   .aligned = aligned,
                   .alpha = alpha,
                   .epsilon = epsilon,
                   .cur_offset = offsets_to_parent(cur),
                   .prev_offset = offsets_to_parent(prev),
                   .copied = {}};
}

// One matching of `cur` to `prev` with the given mode.
std::vector<int32_t> match_with(const Keyframe& cur, const Keyframe& prev, bool aligned,
                                double alpha, double epsilon) {
  const size_t n = cur.components.size();
  const size_t m = prev.components.size();
  FramePair pair = frame_pair(cur, prev, aligned, alpha, epsilon);
  Assignment assignment{std::vector<int32_t>(n, -1), std::vector<int32_t>(m, -1),
                        std::vector<uint8_t>(n, 0)};
  match_identical(pair, assignment);
  pair.copied = copies_of_old(cur, prev, aligned, epsilon * pair.scale, assignment.fixed);
  match_nearest(pair, assignment);
  enforce_group_votes(pair, assignment);
  reassign_twins(pair, assignment);
  rescue_moved_twins(pair, assignment);
  rescue_scaled_parts(pair, assignment);
  return assignment.prev_of;
}

// `frame`'s part descriptors mapped through a similarity (surfaces are not copied: matching reads
// descriptors only).
Keyframe mapped_descriptors(const Keyframe& frame, const Similarity& t) {
  Keyframe out;
  out.components = frame.components;
  out.names = frame.names;
  out.polygons = frame.polygons;
  out.groups = frame.groups;
  auto map = [&](const Vec3& p) { return Vec3(t.scale * (t.rotation * p) + t.translation); };
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (Component& c : out.components) {
    c.centroid = map(c.centroid);
    c.box_center = map(c.box_center);
    c.axes = t.rotation * c.axes;
    c.extents *= t.scale;
    c.area *= t.scale * t.scale;
    c.volume *= t.scale * t.scale * t.scale;
    Vec3 blo = Vec3::Constant(std::numeric_limits<double>::infinity()), bhi = -blo;
    for (int corner = 0; corner < 8; ++corner) {
      Vec3 x;
      for (int k = 0; k < 3; ++k) x[k] = (corner >> k & 1) ? c.bounds_max[k] : c.bounds_min[k];
      blo = blo.cwiseMin(map(x));
      bhi = bhi.cwiseMax(map(x));
    }
    c.bounds_min = blo;
    c.bounds_max = bhi;
    lo = lo.cwiseMin(blo);
    hi = hi.cwiseMax(bhi);
  }
  out.bbox_min = lo;
  out.bbox_max = hi;
  out.scale = t.scale * frame.scale;
  return out;
}

// Matches frame `cur` to `prev`: for each part of `cur`, its part in `prev` or -1. Frames that
// do not look aligned are matched rotation-blind (eq. 3) first; when the pairs found share one
// model transform (fit_model_transform), `prev` is mapped through it and matched again in aligned
// mode, so twins are told apart across a turned-over model too; when they share none, the parts
// moved each on its own and aligned mode is right after all (keyframes without surfaces, where no
// turn can be registered, keep the rotation-blind matching).
FrameMatch match_frames(const Keyframe& cur, const Keyframe& prev, const AnalysisOptions& options,
                        double alpha, double epsilon) {
  const size_t n = cur.components.size();
  const size_t m = prev.components.size();
  assert(n < size_t{INT32_MAX} && m < size_t{INT32_MAX});
  if (n == 0 || m == 0) return {std::vector<int32_t>(n, -1), std::nullopt};
  const double larger = std::max(safe_scale(cur.scale), safe_scale(prev.scale));
  const double tolerance = shape_tolerance(larger, options.tolerance);
  // frames_aligned alone says "aligned" when no part kept its shape, as after a scaling of the
  // whole model: only a model that stayed in place skips the model-transform pass.
  const bool aligned = frames_aligned(cur, prev, options);
  if (aligned && model_in_place(prev, cur, tolerance))
    return {match_with(cur, prev, true, alpha, epsilon), std::nullopt};
  const std::vector<int32_t> blind = match_with(cur, prev, false, alpha, epsilon);
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  for (uint32_t c = 0; c < n; ++c)
    if (blind[c] >= 0) pairs.push_back({static_cast<uint32_t>(blind[c]), c});
  const std::optional<Similarity> model = fit_model_transform(prev, cur, pairs, tolerance);
  // Without surfaces (keyframes built from descriptors) a turn of the model cannot be registered,
  // so "no transform found" is no evidence of alignment, and the paper's matching stands.
  const bool registrable = !cur.surfaces.empty() && !prev.surfaces.empty();
  if (!model)
    return {aligned || registrable ? match_with(cur, prev, true, alpha, epsilon) : blind,
            std::nullopt};
  return {match_with(cur, mapped_descriptors(prev, *model), true, alpha, epsilon), model};
}

// A remembered match fits the two frames: one entry per part of `cur`, each an index into
// `prev` or -1, none twice (a cache entry, or a note someone else wrote, is checked before use).
bool well_formed(const FrameMatch& match, const Keyframe& cur, const Keyframe& prev) {
  if (match.prev_of.size() != cur.components.size()) return false;
  std::vector<uint8_t> taken(prev.components.size(), 0);
  for (int32_t p : match.prev_of) {
    if (p < -1 || p >= int64_t(prev.components.size())) return false;
    if (p >= 0 && taken[size_t(p)]++) return false;
  }
  return true;
}

// The parts of one later frame that still have no predecessor, indexed for frame skipping.
struct OpenParts {
  uint32_t frame;
  std::vector<uint32_t> parts;
  std::vector<uint8_t> taken;
  uint32_t remaining;
  KdTree index;  // over raw [extents, centroid]: "unchanged" is judged per pair of frames
};

OpenParts open_parts(const Keyframe& frame, uint32_t index, const std::vector<Link>& pred) {
  OpenParts open{index, {}, {}, 0, {}};
  std::vector<double> coordinates;
  for (uint32_t c = 0; c < pred.size(); ++c) {
    const Component& part = frame.components[c];
    if (pred[c].ok() || !finite(part)) continue;
    open.parts.push_back(c);
    coordinates.insert(coordinates.end(),
                       {part.extents.x(), part.extents.y(), part.extents.z(), part.centroid.x(),
                        part.centroid.y(), part.centroid.z()});
  }
  open.taken.assign(open.parts.size(), 0);
  open.remaining = static_cast<uint32_t>(open.parts.size());
  open.index = KdTree(std::move(coordinates), 6);
  return open;
}

// Frame skipping (§4.1): part p of frame k, continued by nothing in frame k+1, rejoins the open
// part of the earliest later frame whose descriptor is unchanged: box each within epsilon × the
// larger scale, the same polygon count, and the centroid within that too or moved by less than
// a quarter of the part's own PCA box diagonal (a piece left out of one export and back a little
// moved: mendel90 dd06aec). Anything less strict would let a new part that merely resembles a
// long-deleted one inherit its history. Returns the link or none.
Link rejoin(const std::vector<Keyframe>& frames, uint32_t k, uint32_t p,
            std::vector<OpenParts>& open, double epsilon) {
  const Component& part = frames[k].components[p];
  if (!finite(part)) return {};
  const double point[6] = {part.extents.x(),  part.extents.y(),  part.extents.z(),
                           part.centroid.x(), part.centroid.y(), part.centroid.z()};
  // `open` is kept newest frame first; the earliest reappearance is the one to join.
  for (auto it = open.rbegin(); it != open.rend(); ++it) {
    OpenParts& later = *it;
    if (later.remaining == 0) continue;
    const Keyframe& frame = frames[later.frame];
    const double tolerance =
        epsilon * std::max(safe_scale(frames[k].scale), safe_scale(frame.scale));
    const double moved = std::max(tolerance, 0.25 * part.extents.norm());
    // Extents within `tolerance` and the centroid within `moved` puts the 6-point within their
    // root sum of squares.
    const double radius = std::hypot(tolerance, moved);
    for (const Neighbor& n : later.index.within(point, radius, kTwinLimit)) {
      if (later.taken[n.index]) continue;
      const uint32_t c = later.parts[n.index];
      const Component& other = frame.components[c];
      if (other.polygons != part.polygons) continue;
      if ((other.extents - part.extents).norm() > tolerance) continue;
      if ((other.centroid - part.centroid).norm() > moved) continue;
      later.taken[n.index] = 1;
      --later.remaining;
      return {static_cast<int32_t>(later.frame), static_cast<int32_t>(c)};
    }
  }
  return {};
}

// Frame skipping, second chance. Going from the last frame to the first, a hidden part that
// comes back unchanged can be taken, one step earlier, by a twin that moved or vanished in that
// step (two identical columns: one hidden, the other hidden later) before its own flow's end is
// known. Now every flow's end is known, so, oldest frame first: a part that is bit-identical to a
// part ending a flow in a frame before the previous one — and that is not itself an unchanged
// continuation — rejoins that flow; the predecessor it leaves ends there. A part moved back where
// it was (a revert) is not touched: its old position continues into the moved one, so no flow
// ends there.
// Returns the frames i whose frame i-1 has a part left behind so.
std::vector<uint32_t> rejoin_unchanged(const std::vector<Keyframe>& frames, Correspondence& result,
                                       std::vector<std::vector<uint8_t>>& continued) {
  std::vector<uint32_t> left_behind;
  // Flow ends by exact key, each list in frame order.
  std::map<ExactKey, std::vector<std::pair<uint32_t, uint32_t>>> ends;
  for (uint32_t k = 0; k + 2 < frames.size(); ++k) {
    for (uint32_t q = 0; q < frames[k].components.size(); ++q) {
      if (!continued[k][q] && finite(frames[k].components[q]))
        ends[exact_key(frames[k].components[q])].push_back({k, q});
    }
  }
  if (ends.empty()) return left_behind;
  for (uint32_t i = 2; i < frames.size(); ++i) {
    for (uint32_t c = 0; c < frames[i].components.size(); ++c) {
      const Component& part = frames[i].components[c];
      if (!finite(part)) continue;
      const ExactKey key = exact_key(part);
      const Link pred = result.pred[i][c];
      if (pred.ok() && exact_key(frames[static_cast<uint32_t>(pred.frame)]
                                     .components[static_cast<uint32_t>(pred.component)]) == key) {
        continue;  // an unchanged continuation already
      }
      auto it = ends.find(key);
      if (it == ends.end()) continue;
      // The latest end before the previous frame that is still free.
      auto& list = it->second;
      for (size_t e = list.size(); e-- > 0;) {
        auto [k, q] = list[e];
        if (k + 1 >= i || continued[k][q]) continue;
        if (pred.ok()) {
          // The predecessor left behind now ends a flow: a later part may rejoin it in turn.
          const auto pk = static_cast<uint32_t>(pred.frame);
          const auto pq = static_cast<uint32_t>(pred.component);
          continued[pk][pq] = 0;
          auto& others = ends[exact_key(frames[pk].components[pq])];
          const std::pair<uint32_t, uint32_t> end{pk, pq};
          others.insert(std::upper_bound(others.begin(), others.end(), end), end);
          if (pk + 1 == i && (left_behind.empty() || left_behind.back() != i))
            left_behind.push_back(i);
        }
        result.pred[i][c] = {static_cast<int32_t>(k), static_cast<int32_t>(q)};
        continued[k][q] = 1;
        break;
      }
    }
  }
  return left_behind;
}

// After rejoin_unchanged, frame i-1's parts left behind meet frame i's parts that have no
// predecessor, by the matching's rescue of resized parts (rescue_scaled_parts): a twin that
// comes back exactly where it was hidden had taken, one step earlier, the old part of a
// neighbour that was resized in the same step, which then read as deleted beside an added one.
// Only that pass: the greedy one, run again on what is left, also paired a deleted part with a
// pasted copy of another (the generated 200-part history, frame 58). Aligned frames only (no
// model transform between them), as that pass.
void rematch_left_behind(const std::vector<Keyframe>& frames, uint32_t i,
                         const AnalysisOptions& options, double alpha, double epsilon,
                         Correspondence& result, std::vector<std::vector<uint8_t>>& continued) {
  const Keyframe &cur = frames[i], &prev = frames[i - 1];
  if (result.model[i] || !frames_aligned(cur, prev, options)) return;
  // Parts with a predecessor, and old parts with a successor, take no part: marked as linked.
  Assignment assignment{std::vector<int32_t>(cur.components.size(), -1),
                        std::vector<int32_t>(prev.components.size(), -1),
                        std::vector<uint8_t>(cur.components.size(), 1)};
  std::vector<uint8_t> linked(cur.components.size(), 0);
  for (uint32_t c = 0; c < cur.components.size(); ++c) {
    linked[c] = result.pred[i][c].ok();
    if (linked[c]) assignment.prev_of[c] = 0;
  }
  FramePair pair = frame_pair(cur, prev, true, alpha, epsilon);
  pair.copied = copies_of_old(cur, prev, true, epsilon * pair.scale, linked);
  for (uint32_t p = 0; p < prev.components.size(); ++p)
    if (continued[i - 1][p]) assignment.cur_of[p] = 0;
  const std::vector<int32_t> before = assignment.prev_of;
  rescue_scaled_parts(pair, assignment);
  for (uint32_t c = 0; c < cur.components.size(); ++c) {
    if (before[c] >= 0 || assignment.prev_of[c] < 0) continue;
    const auto p = static_cast<uint32_t>(assignment.prev_of[c]);
    result.pred[i][c] = {static_cast<int32_t>(i - 1), static_cast<int32_t>(p)};
    continued[i - 1][p] = 1;
  }
}

}  // namespace

Correspondence correspond(const std::vector<Keyframe>& frames, const AnalysisOptions& options) {
  const AnalysisOptions defaults;
  const double alpha =
      std::isfinite(options.alpha) ? std::clamp(options.alpha, 0.0, 1.0) : defaults.alpha;
  const double epsilon =
      std::isfinite(options.epsilon) && options.epsilon >= 0 ? options.epsilon : defaults.epsilon;

  Correspondence result;
  result.pred.resize(frames.size());
  result.model.assign(frames.size(), std::nullopt);
  std::vector<std::vector<uint8_t>> continued(frames.size());
  for (size_t j = 0; j < frames.size(); ++j) {
    result.pred[j].assign(frames[j].components.size(), Link{});
    continued[j].assign(frames[j].components.size(), 0);
  }
  // Each frame's matching to the one before it depends on those two frames alone: all of them
  // at once, on every core; the walk below joins them up in order.
  // With a memo (analyze_report's, from the keyframe cache), pairs matched in an earlier run are
  // taken from it.
  MatchMemo* memo = active_match_memo();
  std::vector<uint64_t> digests(memo ? frames.size() : 0);
  parallel_for(digests.size(), [&](size_t k) { digests[k] = match_digest(frames[k]); });
  std::vector<FrameMatch> matches(frames.size());
  parallel_for(frames.size() > 0 ? frames.size() - 1 : 0, [&](size_t k) {
    std::optional<MemoKey> key;
    if (memo) key = match_key(digests[k + 1], digests[k], options);
    if (key)
      if (std::optional<FrameMatch> known = memo->find(*key);
          known && well_formed(*known, frames[k + 1], frames[k])) {
        matches[k + 1] = std::move(*known);
        return;
      }
    matches[k + 1] = match_frames(frames[k + 1], frames[k], options, alpha, epsilon);
    if (key) memo->insert(*key, digests[k + 1], matches[k + 1]);
  });
  std::vector<OpenParts> open;  // newest frame first
  for (size_t i = frames.size(); i-- > 1;) {
    const FrameMatch& matched = matches[i];
    result.model[i] = matched.model;
    const std::vector<int32_t>& match = matched.prev_of;
    for (uint32_t c = 0; c < match.size(); ++c) {
      if (match[c] < 0) continue;
      result.pred[i][c] = {static_cast<int32_t>(i - 1), match[c]};
      continued[i - 1][static_cast<uint32_t>(match[c])] = 1;
    }
    // Leftovers of frame i-1 may rejoin parts open since frame i+1 or later; frame i's own
    // unmatched parts become open only now, as frame i-1 already had its chance at them.
    for (uint32_t p = 0; p < continued[i - 1].size() && !open.empty(); ++p) {
      if (continued[i - 1][p]) continue;
      const Link link = rejoin(frames, static_cast<uint32_t>(i - 1), p, open, epsilon);
      if (!link.ok()) continue;
      result.pred[static_cast<uint32_t>(link.frame)][static_cast<uint32_t>(link.component)] = {
          static_cast<int32_t>(i - 1), static_cast<int32_t>(p)};
      continued[i - 1][p] = 1;
    }
    std::erase_if(open, [](const OpenParts& o) { return o.remaining == 0; });
    OpenParts now = open_parts(frames[i], static_cast<uint32_t>(i), result.pred[i]);
    if (now.remaining > 0) open.push_back(std::move(now));
  }
  for (uint32_t i : rejoin_unchanged(frames, result, continued))
    rematch_left_behind(frames, i, options, alpha, epsilon, result, continued);
  return result;
}

}  // namespace meshlog
