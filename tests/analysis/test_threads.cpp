// The analysis spreads its work over the cores (util/parallel.hpp); what it finds must not depend
// on how many there are.
#include <algorithm>
#include <catch2/catch.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/analyze.hpp"
#include "analysis/make_keyframe.hpp"
#include "generate_sequence.hpp"
#include "util/parallel.hpp"

using namespace meshlog;

namespace {

Timeline analyze_with(const std::vector<Keyframe>& frames, size_t threads) {
  set_max_threads(threads);
  Timeline timeline = analyze(frames);
  set_max_threads(0);
  return timeline;
}

}  // namespace

TEST_CASE("analyze: the same timeline on one thread and on several", "[analysis]") {
  // Every edit kind, twins and model transforms included, so every parallel stage has work.
  GenerateOptions options;
  options.seed = 41;
  options.parts = 120;
  options.frames = 7;
  options.max_edits = 4;
  options.edits = {Edit::move,  Edit::turn,    Edit::turn_twins,     Edit::move_twin,
                   Edit::dent,  Edit::stretch, Edit::transform_model, Edit::duplicate};
  const GeneratedSequence sequence = generate_sequence(options);
  std::vector<Keyframe> frames;
  for (const auto& mesh : sequence.frames) frames.push_back(make_keyframe(mesh));

  const Timeline one = analyze_with(frames, 1);
  for (size_t threads : {2, 3, 8}) {
    INFO(threads << " threads");
    const Timeline many = analyze_with(frames, threads);
    CHECK(many.flow_of == one.flow_of);
    CHECK(many.restores == one.restores);
    REQUIRE(many.events.size() == one.events.size());
    for (size_t e = 0; e < one.events.size(); ++e) {
      const Event& a = one.events[e];
      const Event& b = many.events[e];
      INFO("event " << e);
      CHECK(a.frame == b.frame);
      CHECK(a.op == b.op);
      CHECK(a.flow == b.flow);
      // Bit for bit: each comparison runs the same code on the same data, whatever the thread.
      CHECK(a.translation == b.translation);
      CHECK(a.rotation_degrees == b.rotation_degrees);
      CHECK(a.size == b.size);
      CHECK(a.regions.size() == b.regions.size());
      CHECK(a.transform.rotation == b.transform.rotation);
      CHECK(a.transform.translation == b.transform.translation);
    }
  }
  CHECK(!one.events.empty());
}
