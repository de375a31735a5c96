// What a parallel_for call costs beyond its work: the pool that lives between calls
// (util/parallel) against starting and joining the helper threads on every call, as parallel_for
// did before. The wine rack's cold log makes 64 calls; each trial makes 64 with two indices of
// about 20 µs of arithmetic each, on as many threads as the machine has. Best of 9 trials.
//
//   bench-parallel_for
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "util/parallel.hpp"

namespace {

using Clock = std::chrono::steady_clock;

volatile double g_sink = 0;

void work(size_t i) {
  double x = double(i);
  for (int k = 0; k < 20000; ++k) x = x * 1.0000001 + 1e-9;
  g_sink = g_sink + x;
}

// The old way: threads started per call and joined before it returns.
template <typename Fn>
void threads_per_call(size_t n, Fn&& fn) {
  const size_t threads = std::min<size_t>(std::max(1u, std::thread::hardware_concurrency()), n);
  std::atomic<size_t> next{0};
  auto run = [&] {
    for (size_t i; (i = next.fetch_add(1)) < n;) fn(i);
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(run);
  run();
  for (std::thread& t : pool) t.join();
}

template <typename Call>
double best_ms(Call&& call) {
  double best = 1e300;
  for (int trial = 0; trial < 9; ++trial) {
    const auto start = Clock::now();
    for (int c = 0; c < 64; ++c) call();
    best = std::min(best, std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  return best;
}

}  // namespace

int main() {
  const double inline_ms = best_ms([] {
    for (size_t i = 0; i < 2; ++i) work(i);
  });
  const double pool_ms = best_ms([] { meshlog::parallel_for(2, work); });
  const double spawn_ms = best_ms([] { threads_per_call(2, work); });
  std::printf("64 calls of 2 indices, %u hardware threads, best of 9 trials\n",
              std::thread::hardware_concurrency());
  std::printf("one thread, no call   %8.2f ms\n", inline_ms);
  std::printf("parallel_for (pool)   %8.2f ms\n", pool_ms);
  std::printf("threads per call      %8.2f ms\n", spawn_ms);
  std::printf("pool saves %.2f ms per 64 calls (%.1f us a call)\n", spawn_ms - pool_ms,
              1000 * (spawn_ms - pool_ms) / 64);
}
