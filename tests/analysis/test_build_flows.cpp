#include <catch2/catch.hpp>
#include <string>
#include <utility>
#include <vector>

#include "analysis/build_flows.hpp"

using namespace meshlog;

namespace {

// build_flows reads only the component count and names of a keyframe, so frames are just
// `count` default components, optionally named.
Keyframe frame(uint32_t count, std::vector<std::string> names = {},
               std::vector<int32_t> name_of = {}) {
  Keyframe k;
  k.components.resize(count);
  for (size_t c = 0; c < name_of.size() && c < count; ++c) k.components[c].name = name_of[c];
  k.names = std::move(names);
  return k;
}

Correspondence links(const std::vector<Keyframe>& frames) {
  Correspondence r;
  for (const Keyframe& k : frames) r.pred.emplace_back(k.components.size());
  return r;
}

using Entry = std::pair<uint32_t, uint32_t>;

}  // namespace

TEST_CASE("build_flows: rows sorted by first frame, then length, then file order", "[analysis]") {
  // Frame 0 has four parts: c0 lives two frames, c1 three, c2 one, c3 two (ties with c0, so file
  // order puts c0 first). Frame 1 adds c1, which lives on in frame 2.
  const std::vector<Keyframe> frames = {frame(4), frame(4), frame(3)};
  Correspondence r = links(frames);
  r.pred[1][3] = {0, 0};  // c0 -> f1 c3
  r.pred[1][0] = {0, 1};  // c1 -> f1 c0 -> f2 c2
  r.pred[2][2] = {1, 0};
  r.pred[1][2] = {0, 3};  // c3 -> f1 c2
  r.pred[2][0] = {1, 1};  // f1 c1 (new) -> f2 c0
  // f2 c1 is new in frame 2.
  const Timeline t = build_flows(frames, r);
  REQUIRE(t.flows.size() == 6);
  const std::vector<std::vector<Entry>> expected = {
      {{0, 1}, {1, 0}, {2, 2}},  // id 1: frame 0, three entries
      {{0, 0}, {1, 3}},          // id 2: frame 0, two entries, component 0
      {{0, 3}, {1, 2}},          // id 3: frame 0, two entries, component 3
      {{0, 2}},                  // id 4: frame 0, one entry
      {{1, 1}, {2, 0}},          // id 5: starts in frame 1
      {{2, 1}},                  // id 6: starts in frame 2
  };
  for (size_t k = 0; k < expected.size(); ++k) {
    INFO("flow " << k + 1);
    CHECK(t.flows[k].id == k + 1);
    CHECK(t.flows[k].group == k + 1);
    CHECK(t.flows[k].components == expected[k]);
    for (const auto& [f, c] : expected[k]) CHECK(t.flow_of[f][c] == k + 1);
  }
  CHECK(t.events.empty());
}

TEST_CASE("build_flows: a gap from frame skipping stays one flow", "[analysis]") {
  const std::vector<Keyframe> frames = {frame(2), frame(1), frame(1), frame(2)};
  Correspondence r = links(frames);
  r.pred[1][0] = {0, 0};
  r.pred[2][0] = {1, 0};
  r.pred[3][0] = {2, 0};
  r.pred[3][1] = {0, 1};  // hidden in frames 1-2
  const Timeline t = build_flows(frames, r);
  REQUIRE(t.flows.size() == 2);
  CHECK(t.flows[1].components == std::vector<Entry>{{0, 1}, {3, 1}});
  CHECK(t.flow_of[3][1] == 2);
}

TEST_CASE("build_flows: the name is the newest component's", "[analysis]") {
  const std::vector<Keyframe> frames = {frame(3, {"old", "leg"}, {0, 1, 1}),
                                        frame(3, {"seat", "bolt"}, {0, -1, 7})};
  Correspondence r = links(frames);
  r.pred[1][0] = {0, 0};  // renamed "old" -> "seat"
  r.pred[1][1] = {0, 1};  // "leg" -> unnamed
  r.pred[1][2] = {0, 2};  // "leg" -> a name index out of range
  const Timeline t = build_flows(frames, r);
  REQUIRE(t.flows.size() == 3);
  CHECK(t.flows[0].name == "seat");
  CHECK(t.flows[1].name == "");
  CHECK(t.flows[2].name == "");
}

TEST_CASE("build_flows: malformed links degrade into separate flows", "[analysis]") {
  const std::vector<Keyframe> frames = {frame(2), frame(4)};
  Correspondence r = links(frames);
  r.pred[1][0] = {0, 0};
  r.pred[1][3] = {0, 9};        // a component out of range
  r.pred[1][1] = {0, 0};        // the same predecessor twice: the second is ignored
  r.pred[1][2] = {5, 0};        // a frame that is not earlier
  r.pred[0][1] = {1, 0};        // points forward in time
  r.pred[0].push_back({0, 1});  // more links than components
  const Timeline t = build_flows(frames, r);
  // Every component is in exactly one flow.
  size_t entries = 0;
  for (const Flow& f : t.flows) entries += f.components.size();
  CHECK(entries == 6);
  CHECK(t.flows.size() == 5);
  CHECK(t.flow_of[1][0] == t.flow_of[0][0]);
  for (uint32_t c = 0; c < 4; ++c) CHECK(t.flow_of[1][c] >= 1);

  const Timeline short_links = build_flows(frames, Correspondence{});
  CHECK(short_links.flows.size() == 6);
  CHECK(build_flows({}, Correspondence{}).flows.empty());
}
