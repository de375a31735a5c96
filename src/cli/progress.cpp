#include "cli/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace meshlog {

bool progress_wanted(bool quiet) { return !quiet && isatty(STDERR_FILENO); }

Progress::Progress(bool enabled, std::string title)
    : enabled_(enabled), title_(std::move(title)), start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() {
  if (shown_) std::fprintf(stderr, "\r%s, done.\x1b[K\n", line_.c_str());
}

void Progress::update(size_t done, size_t total, uint64_t polygons) {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::seconds(1)) return;
  if (shown_ && now - last_ < std::chrono::milliseconds(100) && done < total) return;
  last_ = now;
  line_ = fmt::format("{}: {}/{}, {:.1f} M polygons", title_, done, total, polygons / 1e6);
  std::fprintf(stderr, "\r%s\x1b[K", line_.c_str());
  shown_ = true;
}

}  // namespace meshlog
