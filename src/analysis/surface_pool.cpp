#include "analysis/surface_pool.hpp"

#include <cstring>

#include "util/hash.hpp"

namespace meshlog {

namespace {

template <typename T>
bool same_bytes(std::span<const T> a, std::span<const T> b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace

uint64_t surface_content(const SurfaceData& surface) {
  const uint64_t hash =
      hash_bytes(surface.triangles().data(), surface.triangles().size_bytes(),
                 hash_bytes(surface.positions().data(), surface.positions().size_bytes()));
  return hash != 0 ? hash : 1;  // 0 means "not hashed"
}

std::shared_ptr<const SurfaceData> SurfacePool::intern(SurfaceData&& surface) {
  const uint64_t hash = surface.content != 0 ? surface.content : surface_content(surface);
  surface.content = hash;
  std::lock_guard lock(mutex_);
  auto [first, last] = by_hash_.equal_range(hash);
  for (auto it = first; it != last; ++it)
    if (same_bytes(it->second->positions(), surface.positions()) &&
        same_bytes(it->second->triangles(), surface.triangles()))
      return it->second;
  auto shared = std::make_shared<const SurfaceData>(std::move(surface));
  by_hash_.emplace(hash, shared);
  return shared;
}

std::shared_ptr<const SurfaceData> SurfacePool::find(uint64_t content, uint64_t positions,
                                                     uint64_t triangles) {
  std::lock_guard lock(mutex_);
  auto [first, last] = by_hash_.equal_range(content);
  for (auto it = first; it != last; ++it)
    if (it->second->positions().size() == positions && it->second->triangles().size() == triangles)
      return it->second;
  return nullptr;
}

}  // namespace meshlog
