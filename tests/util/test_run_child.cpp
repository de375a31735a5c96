// run_child: the one way git-meshlog, its tests and benchmarks start a program.
#include <fcntl.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <string>

#include "util/run_child.hpp"

using namespace meshlog;

namespace {

ChildOptions shell(const std::string& script) {
  ChildOptions o;
  o.argv = {"sh", "-c", script};
  o.out = o.err = ChildOutput::capture;
  return o;
}

}  // namespace

TEST_CASE("run_child: exit code, both streams and the input, fed and drained together",
          "[util]") {
  // 1 MB through cat both ways: more than a pipe holds, so feeding the input before reading the
  // output would block on both sides.
  ChildOptions cat = shell("cat; echo done >&2; exit 3");
  cat.input = std::string(1 << 20, 'x');
  ChildResult r = run_child(cat);
  CHECK(r.started);
  CHECK(r.exit_code == 3);
  CHECK(r.signal == 0);
  CHECK(r.out == cat.input);
  CHECK(r.err == "done\n");
  CHECK_FALSE(r.truncated);
}

TEST_CASE("run_child: a child that stops reading its input costs no SIGPIPE", "[util]") {
  // The child exits at once; the rest of the input hits a closed pipe (EPIPE, not SIGPIPE,
  // which would end this test program).
  ChildOptions quit = shell("exit 0");
  quit.input = std::string(4 << 20, 'x');
  ChildResult r = run_child(quit);
  CHECK(r.exit_code == 0);
}

TEST_CASE("run_child: the deadline kills, the size cap keeps the head", "[util]") {
  ChildOptions slow = shell("echo started; exec sleep 30");
  slow.timeout_ms = 300;
  ChildResult r = run_child(slow);
  CHECK(r.timed_out);
  CHECK(r.exit_code == -1);
  CHECK(r.signal == SIGKILL);
  CHECK(r.out == "started\n");
  CHECK(r.wall_ms < 10 * 1000);

  // Far more than the cap: the child still runs to its end, only 100 bytes are kept.
  ChildOptions loud = shell("head -c 3000000 /dev/zero; echo after >&2");
  loud.max_capture = 100;
  ChildResult capped = run_child(loud);
  CHECK(capped.exit_code == 0);
  CHECK(capped.out.size() == 100);
  CHECK(capped.truncated);
  CHECK(capped.err == "after\n");
}

TEST_CASE("run_child: cwd, environment and a program that cannot start", "[util]") {
  ChildOptions where = shell("pwd; echo \"$MESHLOG_A-${MESHLOG_B-unset}\"");
  where.cwd = "/";
  where.env = {"MESHLOG_A=1", "MESHLOG_B=2", "MESHLOG_A=3", "MESHLOG_B"};  // last one wins
  ChildResult r = run_child(where);
  CHECK(r.out == "/\n3-unset\n");

  ChildOptions missing;
  missing.argv = {"meshlog-no-such-program"};
  ChildResult none = run_child(missing);
  CHECK_FALSE(none.started);
  CHECK(none.exit_code == -1);
  CHECK(run_helper({"meshlog-no-such-program"}, 1000) == -1);
  CHECK(run_helper_output({"sh", "-c", "echo hi"}, 10 * 1000) ==
        std::optional<std::string>("hi\n"));
  CHECK(run_helper_output({"sh", "-c", "echo hi; exit 1"}, 10 * 1000) == std::nullopt);
  CHECK(run_helper_output({"sh", "-c", "echo hello"}, 10 * 1000, 3) == std::nullopt);
}

TEST_CASE("start_child: a long-lived child reads a pipe we write until we close it", "[util]") {
  int fds[2];
  REQUIRE(pipe2(fds, O_CLOEXEC) == 0);  // the write end must not reach the child
  ChildOptions count;
  count.argv = {"sh", "-c", "n=$(wc -c); exit $((n % 256))"};
  count.input_fd = fds[0];
  pid_t pid = start_child(count);
  close(fds[0]);
  REQUIRE(pid > 0);
  REQUIRE(write(fds[1], "12345", 5) == 5);
  close(fds[1]);
  CHECK(wait_child(pid, 10 * 1000).exit_code == 5);
}
