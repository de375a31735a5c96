// ByteBudget: how many bytes the threads of a parallel_for may hold at once, for work whose
// memory is proportional to a size known before it starts (a model version's blob).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>

#include "util/parallel.hpp"

namespace meshlog {

// take(n) waits until n more bytes fit under the limit, or until nothing is taken (so a piece
// larger than the limit runs alone instead of never); the returned Hold gives them back when it
// goes. Deadlock-free as long as each thread holds at most one Hold of a budget at a time, and
// threads that hold Holds of several budgets take them in the same order.
class ByteBudget {
 public:
  explicit ByteBudget(uint64_t limit) : limit_(limit) {}

  class Hold {
   public:
    Hold(ByteBudget& budget, uint64_t bytes) : budget_(&budget), bytes_(bytes) {}
    Hold(const Hold&) = delete;
    Hold& operator=(const Hold&) = delete;
    ~Hold() { release(); }
    void release() {
      if (!budget_) return;
      {
        std::lock_guard lock(budget_->mutex_);
        budget_->taken_ -= bytes_;
      }
      budget_->freed_.notify_all();
      budget_ = nullptr;
    }

   private:
    ByteBudget* budget_;
    uint64_t bytes_;
  };

  Hold take(uint64_t bytes) {
    std::unique_lock lock(mutex_);
    auto fits = [&] { return taken_ == 0 || taken_ + bytes <= limit_; };
    if (!fits()) {
      const WaitingScope waiting;  // a core is free meanwhile (util/parallel)
      freed_.wait(lock, fits);
    }
    taken_ += bytes;
    return Hold(*this, bytes);
  }

 private:
  std::mutex mutex_;
  std::condition_variable freed_;
  uint64_t limit_;
  uint64_t taken_ = 0;
};

}  // namespace meshlog
