// SurfacePool: one copy of each distinct part surface across the versions of a history. A part
// that did not change between commits is the same bytes in both keyframes, and is kept once.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>

#include "analysis/keyframe.hpp"

namespace meshlog {

class SurfacePool {
 public:
  // The pool's surface equal to `surface` byte for byte, or else `surface` itself, from now on in
  // the pool, with its content hash set. Surfaces with equal hashes are compared in full, so a
  // collision costs a comparison, never a wrong surface. Safe from several threads.
  std::shared_ptr<const SurfaceData> intern(SurfaceData&& surface);

 private:
  std::mutex mutex_;
  std::unordered_multimap<uint64_t, std::shared_ptr<const SurfaceData>> by_hash_;
};

}  // namespace meshlog
