#include "util/parallel.hpp"

namespace meshlog {

namespace {
std::atomic<size_t> g_max_threads{0};
}

size_t max_threads() {
  const size_t set = g_max_threads.load();
  if (set > 0) return set;
  return std::max<size_t>(1, std::thread::hardware_concurrency());
}

void set_max_threads(size_t threads) { g_max_threads.store(threads); }

}  // namespace meshlog
