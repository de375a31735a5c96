// select_components: `check --part` on the table history (table_history: a table, a leg
// removed, a lamp added), whose parts and names are known.
#include <catch2/catch.hpp>
#include <string>

#include "git/repository.hpp"
#include "history/read_history.hpp"
#include "history/select_components.hpp"
#include "support/git_repo.hpp"
#include "support/table_model.hpp"
#include "util/errors.hpp"

using namespace meshlog;
using namespace meshlog::test;

namespace {

struct TableHistory {
  GitRepo git;
  Repository repo;
  Report at_head;  // the log of model.obj up to HEAD (a table with three legs and a lamp)
  TableHistory() : repo((table_history(git), open_repository(git.dir(), GitEnvironment{}))) {
    WalkOptions walk;
    walk.revisions = {"HEAD"};
    walk.path = "model.obj";
    at_head = read_history(repo, walk, AnalysisOptions{});
    REQUIRE(at_head.keyframes.size() == 3);
  }
  KnownGood good(const std::string& blob = "") const {
    return {"model.obj", "HEAD", blob.empty() ? at_head.frames.back().blob : blob,
            &at_head.keyframes.back()};
  }
  std::vector<SelectedComponent> select(const std::string& selector,
                                        const std::string& blob = "") const {
    return select_components(repo, good(blob), selector, AnalysisOptions{}, false, {}, nullptr);
  }
};

// The message and exit code of what `f` throws.
template <typename F>
FatalError thrown(F f) {
  try {
    f();
  } catch (const FatalError& e) {
    return e;
  }
  FAIL("nothing thrown");
  return fatal("");
}

}  // namespace

TEST_CASE("select_components: a name picks every part of that name, no flow id", "[history]") {
  TableHistory h;
  const std::vector<SelectedComponent> legs = h.select("leg");
  CHECK(legs.size() == 3);
  for (size_t i = 0; i < legs.size(); ++i) {
    CHECK(legs[i].name == "leg");
    CHECK(!legs[i].flow);
    if (i > 0) CHECK(legs[i - 1].component < legs[i].component);
  }
  const FatalError none = thrown([&] { h.select("shelf"); });
  CHECK(none.exit_code == 128);
  CHECK(std::string(none.what()) ==
        "fatal: --part 'shelf': no part of 'model.obj' at HEAD has that name; names: lamp, leg, "
        "top");
}

TEST_CASE("select_components: a point picks the nearest part", "[history]") {
  TableHistory h;
  const std::vector<SelectedComponent> lamp = h.select("@0,0,1.7");
  REQUIRE(lamp.size() == 1);
  CHECK(lamp[0].name == "lamp");
  CHECK(!lamp[0].flow);
  CHECK(thrown([&] { h.select("@1,2"); }).exit_code == 129);
}

TEST_CASE("select_components: a flow id is the log's, up to the known-good version", "[history]") {
  TableHistory h;
  uint32_t top = 0;
  for (const Flow& f : h.at_head.timeline.flows)
    if (f.name == "top") top = f.id;
  REQUIRE(top > 0);
  const std::vector<SelectedComponent> picked = h.select(std::to_string(top));
  REQUIRE(picked.size() == 1);
  CHECK(picked[0].name == "top");
  CHECK(picked[0].flow == top);

  const FatalError past = thrown([&] { h.select("99"); });
  CHECK(past.exit_code == 128);
  CHECK(std::string(past.what())
            .find("ids run from 1 to " + std::to_string(h.at_head.timeline.flows.size())) !=
        std::string::npos);
  // The keyframe given is not the newest version of the walk: its parts cannot be numbered.
  const FatalError other = thrown([&] { h.select("1", h.at_head.frames.front().blob); });
  CHECK(std::string(other.what()) ==
        "fatal: --part 1: cannot number the parts of 'model.obj' at HEAD");
}
