// SurfacePool: one copy of each distinct part surface across the versions of a history. A part
// that did not change between commits is the same bytes in both keyframes, and is kept once.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>

#include "analysis/keyframe.hpp"

namespace meshlog {

// The content hash a pool gives a surface (SurfaceData::content): of its positions' and
// triangles' bytes, never 0.
uint64_t surface_content(const SurfaceData& surface);
uint64_t surface_content(std::span<const Vec3> positions,
                         std::span<const std::array<uint32_t, 3>> triangles);

class SurfacePool {
 public:
  // The pool's surface equal to `surface` byte for byte, or else `surface` itself, from now on in
  // the pool, with its content hash set (a hash already set is taken to be surface_content's, as
  // a surface read back from the cache has it). Surfaces with equal hashes are compared in full,
  // so a collision costs a comparison, never a wrong surface. Safe from several threads.
  std::shared_ptr<const SurfaceData> intern(SurfaceData&& surface);
  // The pool's surface equal to `surface` byte for byte, or null; nothing is added. Its content
  // hash is taken as set when it is not 0.
  std::shared_ptr<const SurfaceData> find_equal(const PartSurface& surface);

  // The pool's surface with content hash `content` and these counts of positions and triangles,
  // or null: a surface read back from the cache is found without reading it again. The hash
  // decides here (64 bits and two counts), as it does for the memos keyed by it.
  std::shared_ptr<const SurfaceData> find(uint64_t content, uint64_t positions, uint64_t triangles);

 private:
  std::shared_ptr<const SurfaceData> find_locked(const PartSurface& surface, uint64_t hash) const;

  std::mutex mutex_;
  std::unordered_multimap<uint64_t, std::shared_ptr<const SurfaceData>> by_hash_;
};

}  // namespace meshlog
