// parallel_for: the one way work is spread over the machine's cores. Each index is handed to
// exactly one thread, so a caller that writes its results by index gets the same output whatever
// the thread count; the first exception (lowest index) is rethrown once every index is done.
//
// The calling thread works too, helped by the threads of one pool that lives as long as the
// process (started by the first call that needs them, never more than max_threads() - 1). Before,
// each call started and joined its own: 33 µs a call on the 2-core machine beyond the work
// (bench/parallel_for.cpp), and the wine rack's cold log makes 64 calls (5 ms of its 47, median
// of 30 runs). A nested call (a version's reader inside the loop over versions) never waits for
// a pool thread that is not already working on it: the caller runs every index no helper took.
#pragma once

#include <cstddef>
#include <exception>

namespace meshlog {

// How many threads parallel_for uses at most: std::thread::hardware_concurrency() (read once)
// unless set (0 restores that). Tests set 1 to compare against the parallel result.
size_t max_threads();
void set_max_threads(size_t threads);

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
