// parallel_for: the one way work is spread over the machine's cores. Each index is handed to
// exactly one thread, so a caller that writes its results by index gets the same output whatever
// the thread count; the first exception (lowest index) is rethrown once every index is done.
//
// The calling thread works too, helped by the threads of one pool that lives as long as the
// process. Before, each call started and joined its own: 33 µs a call on the 2-core machine
// beyond the work (bench/parallel_for.cpp), and the wine rack's cold log makes 64 calls (5 ms of
// its 47, median of 30 runs). A nested call (a version's reader inside the loop over versions)
// never waits for a pool thread that is not already working on it: the caller runs every index
// no helper took, and a free helper takes the newest job's indices first. The pool keeps one
// thread a core (or max_threads() - 1, when set higher), and starts more only in the place of
// threads that wait (WaitingScope): without that, a big version's parse ran on one thread while
// the other waited for its turn to read, and the 10-version, 1.6M-triangle history took 3.56 s
// instead of 3.09 s (2.84 s with it).
#pragma once

#include <cstddef>
#include <exception>
#include <mutex>

namespace meshlog {

// How many threads parallel_for uses at most: std::thread::hardware_concurrency() (read once)
// unless set (0 restores that); 1 in a forked child, which must not start threads. Tests set 1
// to compare against the parallel result.
size_t max_threads();
void set_max_threads(size_t threads);

// For as long as it lives, the calling thread counts as waiting (for a budget, a lock): a
// parallel_for started meanwhile whose helpers are all busy may start a thread in its place,
// since a core is free. load_frames' threads wait so while another version is parsed, and that
// parse's own parallel_for would otherwise run on one thread.
class WaitingScope {
 public:
  WaitingScope();
  ~WaitingScope();
  WaitingScope(const WaitingScope&) = delete;
  WaitingScope& operator=(const WaitingScope&) = delete;
};

// m locked, counting as waiting (WaitingScope) while it is not yet.
std::unique_lock<std::mutex> lock_waiting(std::mutex& m);

namespace detail {
// Runs call(context, i) for every i < n on at most `threads` threads (the caller among them) and
// rethrows the exception of the lowest index that threw.
void run_parallel(size_t n, size_t threads, void (*call)(void* context, size_t i), void* context);
}  // namespace detail

template <typename Fn>
void parallel_for(size_t n, Fn&& fn) {
  if (n == 0) return;
  const size_t threads = max_threads() < n ? max_threads() : n;
  if (threads <= 1) {
    for (size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  auto each = [&fn](size_t i) { fn(i); };  // a function's name works as well as a lambda
  detail::run_parallel(
      n, threads, [](void* context, size_t i) { (*static_cast<decltype(each)*>(context))(i); },
      &each);
}

}  // namespace meshlog
