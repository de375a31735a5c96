// End-to-end: `git meshlog blame <path> [<rev>]` through the real git, in throwaway repositories.
#include <catch2/catch.hpp>
#include <filesystem>

#include "support/git_repo.hpp"
#include "support/mesh_builders.hpp"
#include "support/meshlog_runner.hpp"
#include "support/run_process.hpp"
#include "write_mesh.hpp"

using namespace meshlog;
using namespace meshlog::test;

namespace {

// The one output line about the part with this name.
std::string line_of(const std::string& out, const std::string& name) {
  for (const std::string& line : split_lines(out))
    if (contains(line, "\"" + name + "\"")) return line;
  return {};
}

// A model of named boxes of clearly different sizes (so none is a copy of another), far enough
// apart that each is its own part.
struct Parts {
  double post_x = 2;        // moved in one commit
  double arm_length = 0.5;  // resized in one commit
  bool arm = false, lamp = false;
};

std::string model(const Parts& p) {
  Mesh m;
  append(m, box({0, 0, 0.1}, {3, 2, 0.2}), "base");
  append(m, box({p.post_x, 0, 1}, {0.2, 0.3, 1.6}), "post");
  if (p.arm) append(m, box({-1, 0, 1}, {p.arm_length, 0.15, 0.1}), "arm");
  if (p.lamp) append(m, icosphere({0, 0, 2.5}, 0.25, 1), "lamp");
  return write_mesh(m, "obj");
}

struct History {
  GitRepo repo;
  std::string first, arm, moved, lamp, resized;
};

// base and post from the first commit; arm added, post moved, lamp added, an unrelated commit,
// then arm resized.
void make_history(History& h) {
  Parts p;
  h.repo.write("model.obj", model(p));
  h.first = h.repo.commit("base and post");
  p.arm = true;
  h.repo.write("model.obj", model(p));
  h.arm = h.repo.commit("add an arm");
  p.post_x = 1.5;
  h.repo.write("model.obj", model(p));
  h.moved = h.repo.commit("move the post");
  p.lamp = true;
  h.repo.write("model.obj", model(p));
  h.lamp = h.repo.commit("add a lamp");
  h.repo.write("README", "unrelated\n");
  h.repo.commit("docs");
  p.arm_length = 0.9;
  h.repo.write("model.obj", model(p));
  h.resized = h.repo.commit("longer arm");
}

}  // namespace

TEST_CASE("blame: each part is attributed to the commit that created it", "[cli]") {
  History h;
  make_history(h);
  ProcessResult r = git_meshlog(h.repo.dir(), {"blame", "--color=never", "model.obj"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  REQUIRE(split_lines(r.out).size() == 4);
  std::string base = line_of(r.out, "base"), post = line_of(r.out, "post"),
              arm = line_of(r.out, "arm"), lamp = line_of(r.out, "lamp");
  CHECK(contains(base, "added " + h.first.substr(0, 7)));
  CHECK(contains(base, "never changed"));
  CHECK(contains(post, "added " + h.first.substr(0, 7)));
  CHECK(contains(post, "last changed " + h.moved.substr(0, 7)));
  CHECK(contains(post, " moved"));
  CHECK(contains(arm, "added " + h.arm.substr(0, 7)));
  CHECK(contains(arm, "last changed " + h.resized.substr(0, 7)));
  CHECK(contains(arm, "grew"));
  CHECK(contains(lamp, "added " + h.lamp.substr(0, 7)));
  CHECK(contains(r.out, "(Test Author, 2024-01-01)"));
  // Sorted by flow id: the first version's parts come first.
  CHECK(r.out.find("\"lamp\"") > r.out.find("\"post\""));
}

TEST_CASE("blame: at an older revision only that version's parts, changes up to it", "[cli]") {
  History h;
  make_history(h);
  ProcessResult r = git_meshlog(h.repo.dir(), {"blame", "--color=never", "model.obj", h.moved});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(split_lines(r.out).size() == 3);
  CHECK(line_of(r.out, "lamp").empty());
  CHECK(contains(line_of(r.out, "arm"), "never changed"));
}

TEST_CASE("blame: --format=json has the schema and one entry per part", "[cli]") {
  History h;
  make_history(h);
  ProcessResult r = git_meshlog(h.repo.dir(), {"blame", "--format=json", "model.obj"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.out, "\"schema\": \"git-meshlog-blame/1\""));
  CHECK(contains(r.out, h.lamp));
  CHECK(contains(r.out, h.resized));
  CHECK(contains(r.out, "size_increased"));
  CHECK(contains(r.out, "translated"));
}

TEST_CASE("blame: a copied part is added by the commit that copied it", "[cli]") {
  GitRepo repo;
  Mesh m;
  append(m, box({0, 0, 0.1}, {3, 2, 0.2}), "base");
  append(m, box({-1, 0, 1}, {0.2, 0.3, 1.6}), "post");
  repo.write("model.obj", write_mesh(m, "obj"));
  std::string first = repo.commit("one post");
  append(m, box({1, 0, 1}, {0.2, 0.3, 1.6}), "post");
  repo.write("model.obj", write_mesh(m, "obj"));
  std::string copy = repo.commit("copy the post");
  ProcessResult r = git_meshlog(repo.dir(), {"blame", "--color=never", "model.obj"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  std::vector<std::string> lines = split_lines(r.out);
  REQUIRE(lines.size() == 3);
  int from_first = 0, from_copy = 0;
  for (const std::string& l : lines) {
    if (contains(l, "added " + first.substr(0, 7))) ++from_first;
    if (contains(l, "added " + copy.substr(0, 7))) ++from_copy;
  }
  CHECK(from_first == 2);
  CHECK(from_copy == 1);
}

TEST_CASE("blame: malformed input gives a clear message and git's exit codes", "[cli]") {
  History h;
  make_history(h);
  ProcessResult none = git_meshlog(h.repo.dir(), {"blame"});
  CHECK(none.exit_code == 129);
  CHECK(contains(none.err, "error: no path given"));
  CHECK(contains(none.err, "usage: git meshlog blame"));
  ProcessResult opt = git_meshlog(h.repo.dir(), {"blame", "--frobnicate", "model.obj"});
  CHECK(opt.exit_code == 129);
  CHECK(contains(opt.err, "unknown option '--frobnicate'"));
  ProcessResult fmt = git_meshlog(h.repo.dir(), {"blame", "--format=xml", "model.obj"});
  CHECK(fmt.exit_code == 129);
  ProcessResult many = git_meshlog(h.repo.dir(), {"blame", "model.obj", "HEAD", "x"});
  CHECK(many.exit_code == 129);
  ProcessResult rev = git_meshlog(h.repo.dir(), {"blame", "model.obj", "no-such-rev"});
  CHECK(rev.exit_code == 128);
  CHECK(contains(rev.err, "fatal: bad revision 'no-such-rev'"));
  ProcessResult missing = git_meshlog(h.repo.dir(), {"blame", "nothere.obj"});
  CHECK(missing.exit_code == 128);
  CHECK(contains(missing.err, "fatal: "));
  ProcessResult help = git_meshlog(h.repo.dir(), {"blame", "-h"});
  CHECK(help.exit_code == 0);
  CHECK(contains(help.out, "usage: git meshlog blame [<options>] <path> [<rev>]"));

  h.repo.write("model.obj", "not a model\n");
  h.repo.commit("break the file");
  ProcessResult bad = git_meshlog(h.repo.dir(), {"blame", "model.obj"});
  CHECK(bad.exit_code == 128);
  CHECK(contains(bad.err, "fatal: cannot read 'model.obj' at "));

  TempDir outside;
  ProcessResult norepo = git_meshlog(outside.dir(), {"blame", "model.obj"});
  CHECK(norepo.exit_code == 128);
  CHECK(contains(norepo.err, "not a git repository"));
}
