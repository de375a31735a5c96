#include "io/mesh_wire.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "util/byte_wire.hpp"

namespace meshlog {
namespace {

constexpr std::string_view kMagic = "MLW1";

}  // namespace

std::string encode_load_result(const LoadResult& result) {
  const Mesh& m = result.mesh;
  std::string out(kMagic);
  out.reserve(64 + m.positions.size() * 24 + m.triangles.size() * 16);
  put<uint64_t>(out, m.positions.size());
  for (const Vec3& p : m.positions)
    for (int k = 0; k < 3; ++k) put<uint64_t>(out, std::bit_cast<uint64_t>(p[k]));
  put<uint64_t>(out, m.triangles.size());
  for (const auto& t : m.triangles)
    for (uint32_t i : t) put<uint32_t>(out, i);
  put<uint64_t>(out, m.triangle_names.size());
  for (uint32_t n : m.triangle_names) put<uint32_t>(out, n);
  put<uint64_t>(out, m.names.size());
  for (const std::string& n : m.names) put_string(out, n);
  put_string(out, m.format);
  put_string(out, result.error);
  return out;
}

std::optional<LoadResult> decode_load_result(std::string_view bytes) {
  if (!bytes.starts_with(kMagic)) return std::nullopt;
  ByteReader r{bytes.substr(kMagic.size())};
  LoadResult result;
  Mesh& m = result.mesh;
  uint64_t n = r.count(24);
  m.positions.reserve(n);
  for (uint64_t i = 0; i < n && r.ok; ++i) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = std::bit_cast<double>(r.get<uint64_t>());
    if (!p.allFinite()) return std::nullopt;
    m.positions.push_back(p);
  }
  n = r.count(12);
  m.triangles.reserve(n);
  for (uint64_t i = 0; i < n && r.ok; ++i) {
    std::array<uint32_t, 3> t;
    for (uint32_t& v : t) {
      v = r.get<uint32_t>();
      if (v >= m.positions.size()) return std::nullopt;
    }
    m.triangles.push_back(t);
  }
  n = r.count(4);
  if (n != 0 && n != m.triangles.size()) return std::nullopt;
  m.triangle_names.reserve(n);
  for (uint64_t i = 0; i < n && r.ok; ++i) m.triangle_names.push_back(r.get<uint32_t>());
  n = r.count(4);
  for (uint64_t i = 0; i < n && r.ok; ++i) m.names.push_back(r.string());
  for (uint32_t name : m.triangle_names)
    if (name >= m.names.size()) return std::nullopt;
  m.format = r.string();
  result.error = r.string();
  if (!r.ok || !r.in.empty()) return std::nullopt;
  return result;
}

}  // namespace meshlog
