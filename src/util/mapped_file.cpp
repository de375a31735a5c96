#include "util/mapped_file.hpp"

#include <signal.h>
#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>

namespace meshlog {
namespace {

// The live mappings, read by the signal handler: a slot is taken by storing its range with
// `begin` last and given back by clearing `begin` first, and the handler reads `begin` first,
// so it never sees a range that is not whole. Lock-free atomics only (async-signal-safe).
struct Slot {
  std::atomic<uintptr_t> begin{0};
  std::atomic<uintptr_t> end{0};
  std::atomic<std::atomic<bool>*> damaged{nullptr};
};
// Enough for every version of a long history whose cache records stay mapped (their surfaces
// are used where they lie); past it, map_file declines and the caller reads.
constexpr size_t kSlots = 4096;
Slot g_slots[kSlots];
std::mutex g_taking;  // between threads taking slots (the handler never takes it)
struct sigaction g_previous;
uintptr_t g_page = 4096;

void on_sigbus(int sig, siginfo_t* info, void* context) {
  const uintptr_t at = reinterpret_cast<uintptr_t>(info->si_addr);
  for (Slot& slot : g_slots) {
    const uintptr_t begin = slot.begin.load(std::memory_order_acquire);
    if (begin == 0 || at < begin || at >= slot.end.load(std::memory_order_relaxed)) continue;
    // Zeros from the lost page to the end of the mapping, read-only like the file's pages.
    const uintptr_t from = at & ~(g_page - 1);
    void* zeros = mmap(reinterpret_cast<void*>(from), slot.end.load() - from, PROT_READ,
                       MAP_FIXED | MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (zeros == MAP_FAILED) break;
    slot.damaged.load()->store(true);
    return;  // the read is made again, over zeros
  }
  // Not ours: what would have happened without the guard.
  if (g_previous.sa_flags & SA_SIGINFO) {
    g_previous.sa_sigaction(sig, info, context);
  } else if (g_previous.sa_handler != SIG_DFL && g_previous.sa_handler != SIG_IGN) {
    g_previous.sa_handler(sig);
  } else {
    signal(SIGBUS, SIG_DFL);  // the fault comes again on return, and ends the process
  }
}

void install_guard() {
  static std::once_flag once;
  std::call_once(once, [] {
    g_page = uintptr_t(sysconf(_SC_PAGESIZE));
    struct sigaction guard = {};
    guard.sa_sigaction = on_sigbus;
    guard.sa_flags = SA_SIGINFO | SA_ONSTACK;
    sigemptyset(&guard.sa_mask);
    sigaction(SIGBUS, &guard, &g_previous);
  });
}

struct Mapping {
  void* base = nullptr;
  size_t size = 0;
  Slot* slot = nullptr;
  std::atomic<bool> damaged{false};
  ~Mapping() {
    if (slot) slot->begin.store(0, std::memory_order_release);
    munmap(base, size);
  }
};

}  // namespace

std::optional<Bytes> map_file(int fd, size_t size) {
  if (size == 0) return std::nullopt;
  install_guard();
  void* base = mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  if (base == MAP_FAILED) return std::nullopt;
  madvise(base, size, MADV_SEQUENTIAL);
  auto mapping = std::make_shared<Mapping>();
  mapping->base = base;
  mapping->size = size;
  {
    const std::lock_guard lock(g_taking);
    for (Slot& slot : g_slots) {
      if (slot.begin.load(std::memory_order_relaxed) != 0) continue;
      slot.damaged.store(&mapping->damaged);
      slot.end.store(reinterpret_cast<uintptr_t>(base) + size);
      slot.begin.store(reinterpret_cast<uintptr_t>(base), std::memory_order_release);
      mapping->slot = &slot;
      break;
    }
  }
  if (!mapping->slot) return std::nullopt;  // every slot taken: unguarded, so not mapped
  const std::atomic<bool>* damaged = &mapping->damaged;
  const std::string_view view(static_cast<const char*>(base), size);
  return Bytes(std::move(mapping), view, damaged);
}

std::string damage_error(const Bytes& bytes) {
  return bytes.damaged() ? "the file changed while it was read (it got shorter); read it again"
                         : "";
}

}  // namespace meshlog
