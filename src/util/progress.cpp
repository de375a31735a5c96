#include "util/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace meshlog {

bool progress_wanted(bool quiet) { return !quiet && isatty(STDERR_FILENO); }

Progress::Progress(bool enabled, std::string title)
    : enabled_(enabled), title_(std::move(title)), start_(std::chrono::steady_clock::now()) {}

// "Clear to the end of the line": ESC [ K, or on a terminal without escapes (TERM=dumb) spaces
// over what the previous line left, as git's progress does.
static std::string clear_rest(size_t previous, size_t now) {
  const char* term = std::getenv("TERM");
  if (!term || std::strcmp(term, "dumb") != 0) return "\x1b[K";
  return std::string(previous > now ? previous - now : 0, ' ');
}

Progress::~Progress() {
  if (!shown_) return;
  std::string done = line_ + ", done.";
  std::fprintf(stderr, "\r%s%s\n", done.c_str(), clear_rest(line_.size(), done.size()).c_str());
}

void Progress::update(size_t done, size_t total, uint64_t polygons) {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::seconds(1)) return;
  if (shown_ && now - last_ < std::chrono::milliseconds(100) && done < total) return;
  last_ = now;
  size_t previous = line_.size();
  line_ = fmt::format("{}: {}/{}, {:.1f} M polygons", title_, done, total, polygons / 1e6);
  std::fprintf(stderr, "\r%s%s", line_.c_str(), clear_rest(previous, line_.size()).c_str());
  shown_ = true;
}

}  // namespace meshlog
