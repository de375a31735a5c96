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

uint64_t surface_content(const SurfaceData& surface) {
  const uint64_t hash =
      hash_bytes(surface.triangles.data(), surface.triangles.size() * sizeof(surface.triangles[0]),
                 hash_bytes(surface.positions.data(), surface.positions.size() * sizeof(Vec3)));
  return hash != 0 ? hash : 1;  // 0 means "not hashed"
}

std::shared_ptr<const SurfaceData> SurfacePool::intern(SurfaceData&& surface) {
  const uint64_t hash = surface_content(surface);
  surface.content = hash;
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

std::shared_ptr<const SurfaceData> SurfacePool::find(uint64_t content, std::string_view positions,
                                                     std::string_view triangles) {
  auto same = [](const auto& v, std::string_view bytes) {
    return v.size() * sizeof(v[0]) == bytes.size() &&
           (bytes.empty() || std::memcmp(v.data(), bytes.data(), bytes.size()) == 0);
  };
  std::lock_guard lock(mutex_);
  auto [first, last] = by_hash_.equal_range(content);
  for (auto it = first; it != last; ++it)
    if (same(it->second->positions, positions) && same(it->second->triangles, triangles))
      return it->second;
  return nullptr;
}

}  // namespace meshlog
