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

uint64_t surface_content(std::span<const Vec3> positions,
                         std::span<const std::array<uint32_t, 3>> triangles) {
  const uint64_t hash = hash_bytes(triangles.data(), triangles.size_bytes(),
                                   hash_bytes(positions.data(), positions.size_bytes()));
  return hash != 0 ? hash : 1;  // 0 means "not hashed"
}

uint64_t surface_content(const SurfaceData& surface) {
  return surface_content(surface.positions(), surface.triangles());
}

std::shared_ptr<const SurfaceData> SurfacePool::find_locked(const PartSurface& surface,
                                                            uint64_t hash) const {
  auto [first, last] = by_hash_.equal_range(hash);
  for (auto it = first; it != last; ++it)
    if (same_bytes(it->second->positions(), surface.positions) &&
        same_bytes(it->second->triangles(), surface.triangles))
      return it->second;
  return nullptr;
}

std::shared_ptr<const SurfaceData> SurfacePool::find_equal(const PartSurface& surface) {
  const uint64_t hash = surface.content != 0
                            ? surface.content
                            : surface_content(surface.positions, surface.triangles);
  std::lock_guard lock(mutex_);
  return find_locked(surface, hash);
}

std::shared_ptr<const SurfaceData> SurfacePool::intern(SurfaceData&& surface) {
  const uint64_t hash = surface.content != 0 ? surface.content : surface_content(surface);
  surface.content = hash;
  std::lock_guard lock(mutex_);
  const PartSurface probe{surface.positions(), surface.triangles(), hash};
  if (std::shared_ptr<const SurfaceData> known = find_locked(probe, hash)) return known;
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
