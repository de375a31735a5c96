// End-to-end, issue 11 item 5: a model 1e-160 or 1e300 across read as "parts 0, polygons 0" with
// status ok, so a history reported every part deleted. The table model scaled, committed with
// real git, through the log, its JSON and summary.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>

#include "support/git_repo.hpp"
#include "support/meshlog_runner.hpp"
#include "support/run_process.hpp"
#include "support/table_model.hpp"
#include "write_mesh.hpp"

using namespace meshlog::test;

namespace {

std::string scaled_table_obj(double factor, const TableEdits& edits = {}) {
  meshlog::Mesh mesh = table_model(edits);
  for (meshlog::Vec3& p : mesh.positions) p *= factor;
  return meshlog::write_mesh(mesh, "obj");
}

ProcessResult meshlog_in(const GitRepo& repo, std::vector<std::string> args) {
  args.insert(args.begin(), MESHLOG_BINARY);
  return run_process(args, repo.dir(), git_env(repo.dir()));
}

}  // namespace

TEST_CASE("odd scale: a tiny and a huge model keep their parts and ops in a history", "[cli]") {
  const TableEdits edited = {.drop_leg = true, .lamp = true, .top_lift = 0.2};
  struct Case {
    double factor;
    const char* moved;  // the top lifted by 0.2 · factor, as printed
    const char* added;  // the lamp at (0, 0, 1.6) · factor
  };
  for (const Case& c : {Case{1e-160, "moved by (0, 0, 2e-161)", "added at (0, 0, 1.6e-160)"},
                        Case{1e300, "moved by (0, 0, 2e+299)", "added at (0, 0, 1.6e+300)"},
                        Case{1e20, "moved by (0, 0, 2e+19)", "added at (0, 0, 1.6e+20)"}}) {
    INFO("scale " << c.factor);
    GitRepo repo;
    repo.write("model.obj", scaled_table_obj(c.factor));
    repo.commit("a table");
    repo.write("model.obj", scaled_table_obj(c.factor, edited));
    repo.commit("lamp, one leg fewer, top lifted");
    ProcessResult log = meshlog_in(repo, {"--color=never", "model.obj"});
    INFO(log.out << log.err);
    REQUIRE(log.exit_code == 0);
    CHECK(contains(log.out, c.moved));
    CHECK(contains(log.out, c.added));
    CHECK(count(log.out, "deleted") == 1);  // the one leg, not every part
    ProcessResult json = meshlog_in(repo, {"--format=json", "model.obj"});
    CHECK(count(json.out, "\"components\": 5,") == 2);  // top, 4 legs; top, 3 legs, lamp
    ProcessResult summary = meshlog_in(repo, {"summary", "model.obj"});
    CHECK(contains(summary.out, "parts 5\npolygons 368\n"));
  }
}

TEST_CASE("odd scale: JSON numbers of a huge model are in the file's units", "[cli]") {
  GitRepo repo;
  repo.write("model.obj", scaled_table_obj(1e300));
  repo.commit("a table");
  repo.write("model.obj", scaled_table_obj(1e300, {.top_lift = 0.2}));
  repo.commit("top lifted");
  ProcessResult json = meshlog_in(repo, {"--format=json", "model.obj"});
  INFO(json.out << json.err);
  REQUIRE(json.exit_code == 0);
  CHECK(contains(json.out, "\"op\": \"translated\""));
  // 0.2e300 up to the rounding of the file's coordinates: not 0, not null, not the stored unit.
  const std::string key = "\"translation\": [0, 0, ";
  const size_t at = json.out.find(key);
  REQUIRE(at != std::string::npos);
  CHECK(std::strtod(json.out.c_str() + at + key.size(), nullptr) == Approx(2e299).epsilon(1e-12));
}
