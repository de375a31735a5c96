// Timelines here are written by hand as event lists: each rule of §5.3 is checked on a timeline
// where only that rule can apply, then all of them together.
#include <catch2/catch.hpp>

#include "analysis/compress_timeline.hpp"

using namespace meshlog;

namespace {

Timeline with_flows(uint32_t count) {
  Timeline t;
  for (uint32_t id = 1; id <= count; ++id) t.flows.push_back({id, id, "", {}});
  return t;
}

Event event(uint32_t frame, Op op, uint32_t flow, int32_t template_flow = -1) {
  Event e;
  e.frame = frame;
  e.op = op;
  e.flow = flow;
  e.template_flow = template_flow;
  return e;
}

struct Span {
  uint32_t from;
  uint32_t to;
};

void require_columns(const CompressedTimeline& c, const std::vector<Span>& expected) {
  REQUIRE(c.columns.size() == expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    CHECK(c.columns[i].from == expected[i].from);
    CHECK(c.columns[i].to == expected[i].to);
  }
}

CompressOptions only(bool fold, bool disjoint, bool empty) {
  CompressOptions o;
  o.fold_instances = fold;
  o.merge_disjoint = disjoint;
  o.merge_empty = empty;
  return o;
}

}  // namespace

TEST_CASE("compress_timeline: nothing to merge keeps one column per step", "[analysis]") {
  // Flow 1 changes in every step: every step collides with the one before.
  Timeline t = with_flows(1);
  for (uint32_t j = 1; j <= 3; ++j) t.events.push_back(event(j, Op::translated, 1));
  const auto c = compress_timeline(t, 4);
  require_columns(c, {{0, 1}, {1, 2}, {2, 3}});
  REQUIRE(c.events.size() == 3);
  for (uint32_t i = 0; i < 3; ++i) CHECK(c.events[i].column == i);
  REQUIRE(c.rows.size() == 1);
  CHECK(c.rows[0].flow == 1);
}

TEST_CASE("compress_timeline: instanced flows fold into their template's row", "[analysis]") {
  // Flow 2 is an instance of 1 from frame 1, flow 3 an instance of 2 from frame 2 (folds into 1
  // as well), flow 4 is independent. Their later edits equal the template's and are dropped.
  Timeline t = with_flows(4);
  t.events = {event(1, Op::duplicated, 2, 1),         event(1, Op::instanced, 2, 1),
              event(2, Op::polycount_increased, 1),   event(2, Op::polycount_increased, 2),
              event(2, Op::duplicated, 3, 2),         event(2, Op::instanced, 3, 2),
              event(3, Op::translated, 4),            event(3, Op::polycount_increased, 3)};
  const auto c = compress_timeline(t, 4, only(true, false, false));
  REQUIRE(c.rows.size() == 2);
  CHECK(c.rows[0].flow == 1);
  CHECK(c.rows[0].folded == std::vector<uint32_t>{2, 3});
  CHECK(c.rows[1].flow == 4);
  CHECK(c.rows[1].folded.empty());
  // Kept: the births of 2 and 3 (on row 0), 1's edit, 4's move.
  REQUIRE(c.events.size() == 6);
  CHECK(c.events[0].event.flow == 2);
  CHECK(c.events[0].row == 0);
  CHECK(c.events[2].event.flow == 1);
  CHECK(c.events[3].event.flow == 3);
  CHECK(c.events[3].row == 0);
  CHECK(c.events[5].event.flow == 4);
  CHECK(c.events[5].row == 1);
  // Columns untouched by this rule.
  require_columns(c, {{0, 1}, {1, 2}, {2, 3}});
}

TEST_CASE("compress_timeline: without folding every flow is a row", "[analysis]") {
  Timeline t = with_flows(2);
  t.events = {event(1, Op::instanced, 2, 1), event(2, Op::polycount_increased, 1),
              event(2, Op::polycount_increased, 2)};
  const auto c = compress_timeline(t, 3, only(false, false, false));
  REQUIRE(c.rows.size() == 2);
  CHECK(c.rows[1].flow == 2);
  CHECK(c.events.size() == 3);
  CHECK(c.events[2].row == 1);
}

TEST_CASE("compress_timeline: disjoint neighbouring steps merge, against the whole run",
          "[analysis]") {
  // Steps edit flows 1, 2, 1, 3. Step 2 merges with step 1; step 3 collides with the run {1, 2}
  // although not with step 2 alone; step 4 merges with step 3.
  Timeline t = with_flows(3);
  t.events = {event(1, Op::translated, 1), event(2, Op::translated, 2),
              event(3, Op::size_increased, 1), event(4, Op::deleted, 3)};
  const auto c = compress_timeline(t, 5, only(false, true, false));
  require_columns(c, {{0, 2}, {2, 4}});
  REQUIRE(c.events.size() == 4);
  CHECK(c.events[0].column == 0);
  CHECK(c.events[1].column == 0);
  CHECK(c.events[2].column == 1);
  CHECK(c.events[3].column == 1);
}

TEST_CASE("compress_timeline: steps without events join their neighbour", "[analysis]") {
  // Steps 1 and 3 are identical keyframes. Step 1 has no column before it and joins step 2;
  // step 3 joins the column before; step 4 edits flow 1 again and stays apart (disjoint merging
  // is off here).
  Timeline t = with_flows(1);
  t.events = {event(2, Op::translated, 1), event(4, Op::translated, 1)};
  const auto c = compress_timeline(t, 5, only(false, false, true));
  require_columns(c, {{0, 3}, {3, 4}});
  REQUIRE(c.events.size() == 2);
  CHECK(c.events[0].column == 0);
  CHECK(c.events[1].column == 1);
  // With the rule off, the empty steps keep their columns.
  require_columns(compress_timeline(t, 5, only(false, false, false)),
                  {{0, 1}, {1, 2}, {2, 3}, {3, 4}});
  // A timeline of identical keyframes is one column.
  require_columns(compress_timeline(with_flows(1), 4), {{0, 3}});
}

TEST_CASE("compress_timeline: folding, disjoint and empty merging together", "[analysis]") {
  // Step 1 refines flow 1; step 2 copies it as flow 2, an instance; step 3 refines both and moves
  // flow 3; step 4 is empty. Folded, step 2's events belong to flow 1, which step 1 touched, so
  // the steps stay apart; unfolded, flow 2 is disjoint from step 1 and they merge.
  Timeline t = with_flows(3);
  t.events = {event(1, Op::polycount_increased, 1), event(2, Op::duplicated, 2, 1),
              event(2, Op::instanced, 2, 1),        event(2, Op::translated, 2, 1),
              event(3, Op::polycount_increased, 1), event(3, Op::polycount_increased, 2),
              event(3, Op::translated, 3)};
  const auto c = compress_timeline(t, 5);
  require_columns(c, {{0, 1}, {1, 2}, {2, 4}});
  REQUIRE(c.rows.size() == 2);
  CHECK(c.rows[0].folded == std::vector<uint32_t>{2});
  // The instance's refinement in step 3 is its template's: dropped.
  REQUIRE(c.events.size() == 6);
  CHECK(c.events[1].event.op == Op::duplicated);
  CHECK(c.events[1].row == 0);
  CHECK(c.events[1].column == 1);
  CHECK(c.events[5].event.flow == 3);
  CHECK(c.events[5].row == 1);
  CHECK(c.events[5].column == 2);

  const auto unfolded = compress_timeline(t, 5, only(false, true, true));
  require_columns(unfolded, {{0, 2}, {2, 4}});
  CHECK(unfolded.rows.size() == 3);
  CHECK(unfolded.events.size() == 7);
}

TEST_CASE("compress_timeline: bad input is dropped, not trusted", "[analysis]") {
  Timeline t = with_flows(2);
  t.events = {event(0, Op::translated, 1),   // frame 0 has no step before it
              event(9, Op::translated, 1),   // past the last frame
              event(1, Op::translated, 7),   // unknown flow
              event(1, Op::instanced, 1, 2), event(1, Op::instanced, 2, 1),  // a cycle
              event(2, Op::translated, 2)};
  const auto c = compress_timeline(t, 3);
  // The cycle folds nothing: both flows keep their rows.
  REQUIRE(c.rows.size() == 2);
  CHECK(c.rows[0].folded.empty());
  CHECK(c.events.size() == 3);
  for (const auto& placed : c.events) CHECK(placed.column < c.columns.size());
  CHECK(compress_timeline(t, 0).columns.empty());
  CHECK(compress_timeline(t, 1).columns.empty());
}
