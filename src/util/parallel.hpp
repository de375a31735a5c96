// parallel_for: the one way work is spread over the machine's cores. Each index is handed to
// exactly one thread, so a caller that writes its results by index gets the same output whatever
// the thread count; the first exception (lowest index) is rethrown once every thread is done.
//
// Threads are started per call and joined before it returns (no pool living between calls): the
// calls are few and each is worth milliseconds, so the ~20 µs a thread costs to start is noise,
// and nothing outlives a command or has to be shut down.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace meshlog {

// How many threads parallel_for uses at most: std::thread::hardware_concurrency() unless set
// (0 restores that). Tests set 1 to compare against the parallel result.
size_t max_threads();
void set_max_threads(size_t threads);

template <typename Fn>
void parallel_for(size_t n, Fn&& fn) {
  if (n == 0) return;
  const size_t threads = std::min(max_threads(), n);
  if (threads <= 1) {
    for (size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  std::atomic<size_t> next{0};
  std::vector<std::exception_ptr> failures(n);
  auto work = [&] {
    for (size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        fn(i);
      } catch (...) {
        failures[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : failures)
    if (e) std::rethrow_exception(e);
}

}  // namespace meshlog
