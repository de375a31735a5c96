// Progress: a one-line counter on stderr, like git's "Receiving objects: 37/120", shown only
// when stderr is a terminal, the user did not ask for quiet, and the work has taken over a second.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace meshlog {

class Progress {
 public:
  // enabled: the caller's decision (stderr is a terminal and no --quiet); see progress_wanted().
  Progress(bool enabled, std::string title);
  ~Progress();  // ends the line with ", done." when anything was shown
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Thread-safe. Redraws at most ten times a second.
  void update(size_t done, size_t total, uint64_t polygons);

 private:
  bool enabled_;
  std::string title_;
  std::chrono::steady_clock::time_point start_, last_;
  bool shown_ = false;
  std::string line_;
  std::mutex mutex_;
};

// stderr is a terminal and quiet is false.
bool progress_wanted(bool quiet);

}  // namespace meshlog
