// What a parallel_for call costs beyond its work: the pool that lives between calls
// (util/parallel) against starting and joining the helper threads on every call, as parallel_for
// did before. The wine rack's cold log makes 64 calls; each trial makes 64 with two indices of
// about 20 µs of arithmetic each, on as many threads as the machine has. Best of 9 trials.
//
// Then the first call of a process, when the pool's helper is started: in each of 21 fresh
// processes, the caller works 5 ms on index 0 while the helper should take index 1; how long after
// the call index 1 starts (the caller takes it itself at 5 ms when the helper is not there by
// then). Beside it, a plain std::thread started the same way while its creator works 5 ms.
//
//   bench-parallel_for
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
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

void busy_ms(double ms) {
  const auto until = Clock::now() + std::chrono::duration<double, std::milli>(ms);
  while (Clock::now() < until) work(0);
}

double since_ms(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// In a fresh process: when the second thread starts its work, in ms after it was asked for.
double first_start_ms(bool pool) {
  std::atomic<double> started{-1};
  const auto start = Clock::now();
  if (pool) {
    meshlog::parallel_for(2, [&](size_t i) {
      if (i == 0)
        busy_ms(5);
      else
        started = since_ms(start);
    });
  } else {
    std::thread helper([&] { started = since_ms(start); });
    busy_ms(5);
    helper.join();
  }
  return started;
}

// Runs this program again `runs` times with --first-call <kind>; their answers, sorted.
std::vector<double> fresh_processes(const char* self, const char* kind, int runs) {
  std::vector<double> out;
  const std::string command = std::string("'") + self + "' --first-call " + kind;
  for (int r = 0; r < runs; ++r) {
    FILE* child = popen(command.c_str(), "r");
    double ms = -1;
    if (child) {
      if (std::fscanf(child, "%lf", &ms) != 1) ms = -1;
      pclose(child);
    }
    out.push_back(ms);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--first-call") == 0) {
    std::printf("%.3f\n", first_start_ms(std::strcmp(argv[2], "pool") == 0));
    return 0;
  }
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

  std::printf("\nfirst call of a process, 21 processes: ms until the second thread works\n");
  for (const char* kind : {"thread", "pool"}) {
    const std::vector<double> ms = fresh_processes(argv[0], kind, 21);
    std::printf(
        "%-28s median %6.2f  max %6.2f\n",
        std::strcmp(kind, "pool") == 0 ? "parallel_for's helper" : "std::thread, creator busy",
        ms[ms.size() / 2], ms.back());
  }
}
