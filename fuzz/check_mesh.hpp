// check_mesh: what every fuzz target of a reader asserts about its result, beyond "no crash":
// the Mesh invariants of io/mesh.hpp hold for every result the readers call good.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "io/load_mesh.hpp"

namespace meshlog::fuzz {

// Aborts (a finding for libFuzzer) when `r` is ok and its mesh breaks an invariant: a
// non-finite position, an index past #V, triangle_names neither empty nor #F long, or a name
// index past `names`. A failed result must carry no triangles.
inline void check_mesh(const LoadResult& r) {
  const Mesh& m = r.mesh;
  if (!r.ok()) {
    if (!m.triangles.empty() || r.error.find('\n') != std::string::npos) std::abort();
    return;
  }
  for (const Vec3& p : m.positions)
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) std::abort();
  for (const auto& t : m.triangles)
    for (uint32_t i : t)
      if (i >= m.positions.size()) std::abort();
  if (!m.triangle_names.empty() && m.triangle_names.size() != m.triangles.size()) std::abort();
  for (uint32_t n : m.triangle_names)
    if (n >= m.names.size()) std::abort();
}

// One libFuzzer input read as the program reads a file called `name`, then checked.
inline int load_and_check(const uint8_t* data, size_t size, std::string_view name,
                          const SiblingReader& siblings = {}, const ReadLimits& limits = {}) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  check_mesh(load_mesh(bytes, name, siblings, limits));
  return 0;
}

}  // namespace meshlog::fuzz
