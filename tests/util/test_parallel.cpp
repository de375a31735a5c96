// parallel_for runs on a pool that outlives each call: every index once, nested calls that
// cannot deadlock, the lowest index's exception, and a forked child that starts no thread.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "util/parallel.hpp"

namespace meshlog {
namespace {

TEST_CASE("parallel_for: every index exactly once, on 1 to 8 threads", "[util]") {
  for (size_t threads : {1, 2, 3, 8}) {
    set_max_threads(threads);
    for (size_t n : {1, 2, 7, 1000}) {
      std::vector<std::atomic<int>> seen(n);
      parallel_for(n, [&](size_t i) { ++seen[i]; });
      size_t once = 0;
      for (const auto& s : seen) once += s == 1;
      CHECK(once == n);
    }
  }
  set_max_threads(0);
  CHECK(max_threads() >= 1);
}

TEST_CASE("parallel_for: more than one thread works when asked", "[util]") {
  // Each index waits (10 s at most, for a loaded machine) until two threads are inside at once:
  // with two threads allowed, a helper from the pool joins the caller.
  set_max_threads(2);
  std::atomic<int> inside{0}, together{0};
  parallel_for(2, [&](size_t) {
    ++inside;
    for (int spin = 0; spin < 20000 && inside < 2; ++spin) usleep(500);
    if (inside == 2) ++together;
  });
  set_max_threads(0);
  CHECK(together == 2);
}

TEST_CASE("parallel_for: nested calls finish and cover every pair", "[util]") {
  set_max_threads(3);
  std::vector<std::atomic<int>> seen(40 * 30);
  parallel_for(40, [&](size_t i) {
    parallel_for(30, [&](size_t j) {
      parallel_for(2, [&](size_t) {});
      ++seen[i * 30 + j];
    });
  });
  set_max_threads(0);
  size_t once = 0;
  for (const auto& s : seen) once += s == 1;
  CHECK(once == seen.size());
}

TEST_CASE("parallel_for: a thread that waits leaves its core to a nested call", "[util]") {
  // On two threads: one index waits (as load_frames' threads wait for their turn to read) until
  // the other's nested call has had two threads inside at once, which takes a thread started in
  // the waiting one's place.
  set_max_threads(2);
  std::atomic<int> inner_together{0};
  std::atomic<bool> done{false};
  parallel_for(2, [&](size_t i) {
    if (i == 0) {
      const WaitingScope waiting;
      for (int spin = 0; spin < 40000 && !done; ++spin) usleep(500);
      return;
    }
    std::atomic<int> inside{0};
    parallel_for(2, [&](size_t) {
      ++inside;
      for (int spin = 0; spin < 20000 && inside < 2; ++spin) usleep(500);
      if (inside == 2) ++inner_together;
    });
    done = true;
  });
  set_max_threads(0);
  CHECK(inner_together == 2);
}

TEST_CASE("parallel_for: the lowest index's exception, after every other index ran", "[util]") {
  set_max_threads(2);
  std::atomic<int> ran{0};
  std::string what;
  try {
    parallel_for(100, [&](size_t i) {
      ++ran;
      if (i == 17 || i == 60 || i == 99) throw std::runtime_error("index " + std::to_string(i));
    });
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  CHECK(what == "index 17");
  CHECK(ran == 100);
  // The pool still works after a call that threw.
  std::atomic<int> after{0};
  parallel_for(10, [&](size_t) { ++after; });
  CHECK(after == 10);
  set_max_threads(0);
}

TEST_CASE("parallel_for: a forked child runs every index on its own thread", "[util]") {
  // The parent's helpers are not in the child, and starting a thread there can hang it (locks
  // its parent's threads held): the child runs all of them itself, and does not hang.
  set_max_threads(2);
  parallel_for(4, [](size_t) {});  // the parent's pool threads exist now
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const std::thread::id self = std::this_thread::get_id();
    std::atomic<int> count{0}, elsewhere{0};
    parallel_for(50, [&](size_t) {
      ++count;
      if (std::this_thread::get_id() != self) ++elsewhere;
    });
    _exit(count == 50 && elsewhere == 0 && max_threads() == 1 ? 0 : 1);
  }
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  CHECK(max_threads() == 2);  // the parent's own setting
  set_max_threads(0);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
}

}  // namespace
}  // namespace meshlog
