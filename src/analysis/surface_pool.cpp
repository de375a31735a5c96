#include "analysis/surface_pool.hpp"

#include <cstring>

#include "util/hash.hpp"

namespace meshlog {

namespace {

template <typename T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace

std::shared_ptr<const SurfaceData> SurfacePool::intern(SurfaceData&& surface) {
  const uint64_t hash = hash_bytes(surface.triangles.data(),
                                   surface.triangles.size() * sizeof(surface.triangles[0]),
                                   hash_bytes(surface.positions.data(),
                                              surface.positions.size() * sizeof(Vec3)));
  surface.content = hash != 0 ? hash : 1;  // 0 means "not hashed"
  std::lock_guard lock(mutex_);
  auto [first, last] = by_hash_.equal_range(hash);
  for (auto it = first; it != last; ++it)
    if (same_bytes(it->second->positions, surface.positions) &&
        same_bytes(it->second->triangles, surface.triangles))
      return it->second;
  auto shared = std::make_shared<const SurfaceData>(std::move(surface));
  by_hash_.emplace(hash, shared);
  return shared;
}

}  // namespace meshlog
