#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <vector>

#include "util/byte_budget.hpp"
#include "util/parallel.hpp"

namespace meshlog {
namespace {

TEST_CASE("ByteBudget: holds never sum past the limit, a piece over it runs alone", "[util]") {
  // 200 pieces of 1..100 bytes and a few of 500 under a limit of 150, on up to 6 threads:
  // at every moment the bytes held fit the limit, unless one piece is held alone.
  for (size_t threads : {1, 2, 6}) {
    set_max_threads(threads);
    ByteBudget budget(150);
    std::atomic<uint64_t> held{0};
    std::atomic<int> pieces{0}, violations{0}, done{0};
    parallel_for(200, [&](size_t i) {
      const uint64_t bytes = i % 50 == 0 ? 500 : 1 + (i * 37) % 100;
      ByteBudget::Hold hold = budget.take(bytes);
      const uint64_t now = held += bytes;
      const int together = ++pieces;
      if (now > 150 && together > 1) ++violations;
      for (volatile int spin = 0; spin < 2000; spin = spin + 1) {
      }
      held -= bytes;
      --pieces;
      ++done;
    });
    CHECK(violations == 0);
    CHECK(done == 200);
    CHECK(held == 0);
  }
  set_max_threads(0);
}

TEST_CASE("ByteBudget: a hold released early lets the next one in", "[util]") {
  // Released by hand (twice), then destroyed: the bytes are given back exactly once, so the
  // budget's count neither keeps them nor goes below zero and wraps.
  ByteBudget budget(10);
  ByteBudget::Hold first = budget.take(10);
  first.release();
  first.release();
  ByteBudget::Hold second = budget.take(10);  // waits forever if first still holds any of its 10
  second.release();
  ByteBudget::Hold third = budget.take(10);
  SUCCEED();
}

}  // namespace
}  // namespace meshlog
