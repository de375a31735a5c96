#include "util/parallel.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace meshlog {

namespace {

std::atomic<size_t> g_max_threads{0};

size_t hardware_threads() {
  static const size_t n = std::max<size_t>(1, std::thread::hardware_concurrency());
  return n;
}

// One parallel_for call: its indices are claimed one at a time from `next`.
struct Job {
  size_t n = 0;
  size_t helpers = 0;  // pool threads that may join (threads - 1)
  void (*call)(void*, size_t) = nullptr;
  void* context = nullptr;
  std::atomic<size_t> next{0};
  size_t users = 0;  // pool threads inside work(); guarded by Pool::mutex
  std::mutex failure_mutex;
  size_t failed_index = 0;
  std::exception_ptr failure;  // of the lowest index that threw

  bool open() const { return next.load(std::memory_order_relaxed) < n; }

  void work() {
    for (size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        call(context, i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure || i < failed_index) {
          failure = std::current_exception();
          failed_index = i;
        }
      }
    }
  }
};

// Threads that sleep until a job has room for them. Never destroyed: its threads are detached
// and sleep through the process's exit, so no destructor races a helper still returning.
class Pool {
 public:
  void run(Job& job) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // As many helpers as the job may take should be free to. Beyond one thread a core, more
      // are started only in the place of threads that wait (WaitingScope): a version's reader
      // while the other threads wait for their turn to read (load_frames).
      const size_t limit = std::min(4 * hardware_threads(),
                                    std::max(job.helpers, hardware_threads() - 1) + waiting_);
      for (size_t free = idle_ + starting_; free < job.helpers && workers_ < limit; ++free) {
        start_helper();
        ++workers_;
        ++starting_;
      }
      jobs_.push_back(&job);
    }
    wake_.notify_all();
    job.work();
    std::unique_lock<std::mutex> lock(mutex_);
    jobs_.erase(std::find(jobs_.begin(), jobs_.end(), &job));
    done_.wait(lock, [&] { return job.users == 0; });
  }

  // A thread enters or leaves a WaitingScope.
  void count_waiting(bool entering) {
    std::lock_guard<std::mutex> lock(mutex_);
    entering ? ++waiting_ : --waiting_;
  }

 private:
  // The newest job with room: a nested call's indices before the next ones of the call around it.
  Job* pickable() {
    for (auto it = jobs_.rbegin(); it != jobs_.rend(); ++it)
      if ((*it)->users < (*it)->helpers && (*it)->open()) return *it;
    return nullptr;
  }

  // A new thread may start on its creator's core, and then runs only once the scheduler moves one
  // of them, up to a tick later while the creator stays busy (`bench-parallel_for`: a helper
  // started that way came in after up to 4 ms). Started on the other cores it runs at once, and
  // from then on it may run anywhere the process may.
  void start_helper() {
    pthread_attr_t attr;
    pthread_attr_init(&attr);
    struct Start {
      Pool* pool;
      cpu_set_t allowed;
      bool pinned;
    };
    auto* start = new Start{this, {}, false};
    if (sched_getaffinity(0, sizeof start->allowed, &start->allowed) == 0) {
      cpu_set_t elsewhere = start->allowed;
      const int here = sched_getcpu();
      if (here >= 0 && here < CPU_SETSIZE) CPU_CLR(here, &elsewhere);
      start->pinned = CPU_COUNT(&elsewhere) > 0 &&
                      pthread_attr_setaffinity_np(&attr, sizeof elsewhere, &elsewhere) == 0;
    }
    const auto body = [](void* p) -> void* {
      Start* s = static_cast<Start*>(p);
      if (s->pinned) sched_setaffinity(0, sizeof s->allowed, &s->allowed);
      Pool* pool = s->pool;
      delete s;
      pool->loop();
      return nullptr;
    };
    pthread_t thread;
    int failed = pthread_create(&thread, &attr, body, start);
    pthread_attr_destroy(&attr);
    if (failed && start->pinned) {
      // The affinity refused (a cpuset that changed since it was read): start it plainly.
      start->pinned = false;
      failed = pthread_create(&thread, nullptr, body, start);
    }
    if (failed) {
      delete start;
      throw std::system_error(failed, std::generic_category(), "starting a thread");
    }
    pthread_detach(thread);
  }

  void loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    --starting_;
    for (;;) {
      Job* job = nullptr;
      ++idle_;
      wake_.wait(lock, [&] { return (job = pickable()) != nullptr; });
      --idle_;
      ++job->users;
      lock.unlock();
      job->work();
      lock.lock();
      if (--job->users == 0) done_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::vector<Job*> jobs_;
  size_t workers_ = 0;
  size_t idle_ = 0;      // waiting for a job
  size_t starting_ = 0;  // started, not yet waiting
  size_t waiting_ = 0;   // threads inside a WaitingScope
};

std::atomic<Pool*> g_pool{nullptr};

// A forked child has none of the pool's threads, and may have inherited locks that threads of
// its parent held (the allocator's, the pool's): a thread started there may never run (under
// ASan a child's new helper had not come in after 1 s). So a forked child runs every
// parallel_for on its own thread, and any pool it asks for is a new one that never starts a
// thread. The parent's pool is left as it is.
std::atomic<bool> g_forked_child{false};

void forget_pool_in_child() {
  g_forked_child.store(true);
  g_pool.store(nullptr);
}

// Registered before main, so that no fork is ever made without it.
[[maybe_unused]] const bool g_atfork_registered =
    pthread_atfork(nullptr, nullptr, forget_pool_in_child) == 0;

Pool& pool() {
  Pool* p = g_pool.load();
  if (p) return *p;
  Pool* fresh = new Pool;
  if (g_pool.compare_exchange_strong(p, fresh)) return *fresh;
  delete fresh;
  return *p;
}

}  // namespace

WaitingScope::WaitingScope() {
  pool().count_waiting(true);
}

WaitingScope::~WaitingScope() {
  pool().count_waiting(false);
}

std::unique_lock<std::mutex> lock_waiting(std::mutex& m) {
  std::unique_lock<std::mutex> lock(m, std::try_to_lock);
  if (!lock.owns_lock()) {
    const WaitingScope waiting;
    lock.lock();
  }
  return lock;
}

size_t max_threads() {
  if (g_forked_child.load(std::memory_order_relaxed)) return 1;
  const size_t set = g_max_threads.load();
  return set > 0 ? set : hardware_threads();
}

void set_max_threads(size_t threads) { g_max_threads.store(threads); }

namespace detail {

void run_parallel(size_t n, size_t threads, void (*call)(void*, size_t), void* context) {
  Job job;
  job.n = n;
  job.helpers = threads - 1;
  job.call = call;
  job.context = context;
  pool().run(job);
  if (job.failure) std::rethrow_exception(job.failure);
}

}  // namespace detail

}  // namespace meshlog
