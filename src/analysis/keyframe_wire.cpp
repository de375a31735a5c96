#include "analysis/keyframe_wire.hpp"

#include <cmath>
#include <cstring>

#include "analysis/surface_pool.hpp"
#include "util/byte_wire.hpp"
#include "util/hash.hpp"

namespace meshlog {

namespace {

constexpr std::string_view kMagic = "MLK1";
constexpr uint32_t kByteOrder = 0x01020304;

}  // namespace

void put_descriptors(std::string& out, const Keyframe& k) {
  put<uint64_t>(out, k.polygons);
  put<uint32_t>(out, k.groups);
  put_doubles(out, k.bbox_min);
  put_doubles(out, k.bbox_max);
  put<double>(out, k.scale);
  put<int32_t>(out, k.unit_exponent);
  put<uint64_t>(out, k.geometry_hash);
  put<uint64_t>(out, k.names.size());
  for (const std::string& name : k.names) put_string(out, name);
  put<uint64_t>(out, k.components.size());
  for (const Component& c : k.components) {
    put<uint32_t>(out, c.polygons);
    put<double>(out, c.area);
    put_doubles(out, c.centroid);
    put_doubles(out, c.axes);
    put_doubles(out, c.extents);
    put_doubles(out, c.box_center);
    put<double>(out, c.volume);
    put<int32_t>(out, c.parent);
    put<uint32_t>(out, c.group);
    put<int32_t>(out, c.name);
    put_doubles(out, c.bounds_min);
    put_doubles(out, c.bounds_max);
    put<uint64_t>(out, c.hash);
  }
}

KeyframeRecord encode_keyframe_pieces(std::string_view key, const StoredKeyframe& stored) {
  const Keyframe& k = stored.keyframe;
  KeyframeRecord record;
  std::string& out = record.own;
  out = kMagic;
  out.reserve(256 + key.size() + k.components.size() * 240 + k.surfaces.size() * 16);
  size_t own_begin = 0;
  // The surfaces' arrays stay where they are: the record refers to them.
  auto put_run = [&](const auto& v) {
    put<uint64_t>(out, v.size());
    record.runs.push_back({nullptr, own_begin, out.size() - own_begin});
    own_begin = out.size();
    record.runs.push_back({reinterpret_cast<const char*>(v.data()), 0, v.size() * sizeof(v[0])});
  };
  put<uint32_t>(out, kByteOrder);
  put_string(out, key);
  put_string(out, stored.format);
  put_string(out, stored.warning);
  put_descriptors(out, k);
  put<uint64_t>(out, k.surfaces.size());
  for (const auto& s : k.surfaces) {
    // Where decode looks for it in the pool (the same bytes whether or not a pool made it).
    put<uint64_t>(out, s->content != 0 ? s->content : surface_content(*s));
    put_run(s->positions);
    put_run(s->triangles);
  }
  record.runs.push_back({nullptr, own_begin, out.size() - own_begin});
  HashStream hash;
  for (std::string_view piece : record.pieces()) hash.add(piece.data(), piece.size());
  put<uint64_t>(out, hash.value());
  record.runs.push_back({nullptr, out.size() - 8, 8});
  return record;
}

std::vector<std::string_view> KeyframeRecord::pieces() const {
  std::vector<std::string_view> out;
  out.reserve(runs.size());
  for (const Run& r : runs)
    if (r.size > 0) out.emplace_back(r.data ? r.data : own.data() + r.begin, r.size);
  return out;
}

std::string encode_keyframe(std::string_view key, const StoredKeyframe& stored) {
  const KeyframeRecord record = encode_keyframe_pieces(key, stored);
  const std::vector<std::string_view> pieces = record.pieces();
  size_t size = 0;
  for (std::string_view piece : pieces) size += piece.size();
  std::string out;
  out.reserve(size);
  for (std::string_view piece : pieces) out += piece;
  return out;
}

std::optional<StoredKeyframe> decode_keyframe(std::string_view bytes, std::string_view key,
                                              SurfacePool* pool) {
  if (bytes.size() < kMagic.size() + 8 || !bytes.starts_with(kMagic)) return std::nullopt;
  const std::string_view body = bytes.substr(0, bytes.size() - 8);
  uint64_t sum;
  std::memcpy(&sum, bytes.data() + body.size(), 8);
  if (sum != hash_bytes(body.data(), body.size())) return std::nullopt;

  NumberReader r;
  r.in = body.substr(kMagic.size());
  if (r.get<uint32_t>() != kByteOrder || r.string() != key) return std::nullopt;
  StoredKeyframe out;
  out.format = r.string();
  out.warning = r.string();
  Keyframe& k = out.keyframe;
  k.polygons = r.get<uint64_t>();
  k.groups = r.get<uint32_t>();
  k.bbox_min = r.doubles<Vec3>();
  k.bbox_max = r.doubles<Vec3>();
  k.scale = r.number();
  k.unit_exponent = r.get<int32_t>();
  k.geometry_hash = r.get<uint64_t>();
  const uint64_t names = r.count(4);
  for (uint64_t i = 0; i < names && r.ok; ++i) k.names.push_back(r.string());
  const uint64_t n = r.count(4 + 8 * 26 + 4 * 3 + 8);  // a component's bytes
  k.components.resize(n);
  for (Component& c : k.components) {
    c.polygons = r.get<uint32_t>();
    c.area = r.number();
    c.centroid = r.doubles<Vec3>();
    c.axes = r.doubles<Eigen::Matrix3d>();
    c.extents = r.doubles<Vec3>();
    c.box_center = r.doubles<Vec3>();
    c.volume = r.number();
    c.parent = r.get<int32_t>();
    c.group = r.get<uint32_t>();
    c.name = r.get<int32_t>();
    c.bounds_min = r.doubles<Vec3>();
    c.bounds_max = r.doubles<Vec3>();
    c.hash = r.get<uint64_t>();
  }
  if (!r.ok || !r.numbers_ok) return std::nullopt;
  uint64_t polygons = 0;
  for (const Component& c : k.components) {
    if (c.parent < -1 || c.parent >= int64_t(n) || c.group >= k.groups || c.name < -1 ||
        c.name >= int64_t(k.names.size()))
      return std::nullopt;
    polygons += c.polygons;
  }
  if (polygons != k.polygons || k.groups > n) return std::nullopt;

  const uint64_t surfaces = r.count(24);
  if (surfaces != 0 && surfaces != n) return std::nullopt;
  k.surfaces.reserve(surfaces);
  for (uint64_t c = 0; c < surfaces && r.ok; ++c) {
    const uint64_t content = r.get<uint64_t>();
    const std::string_view positions = r.array_bytes(sizeof(Vec3));
    const std::string_view triangles = r.array_bytes(sizeof(std::array<uint32_t, 3>));
    if (!r.ok || triangles.size() != k.components[c].polygons * sizeof(std::array<uint32_t, 3>))
      return std::nullopt;
    // A surface the pool has (an unchanged part, read in another version's record) was checked
    // when it came in.
    if (pool)
      if (std::shared_ptr<const SurfaceData> known = pool->find(content, positions, triangles)) {
        k.surfaces.push_back(std::move(known));
        continue;
      }
    SurfaceData s;
    s.positions.resize(positions.size() / sizeof(Vec3));
    s.triangles.resize(triangles.size() / sizeof(std::array<uint32_t, 3>));
    if (!positions.empty()) std::memcpy(s.positions.data(), positions.data(), positions.size());
    if (!triangles.empty()) std::memcpy(s.triangles.data(), triangles.data(), triangles.size());
    for (const Vec3& p : s.positions)
      if (!p.allFinite()) return std::nullopt;
    for (const auto& t : s.triangles)
      for (uint32_t v : t)
        if (v >= s.positions.size()) return std::nullopt;
    k.surfaces.push_back(pool ? pool->intern(std::move(s))
                              : std::make_shared<const SurfaceData>(std::move(s)));
  }
  if (!r.ok || !r.in.empty()) return std::nullopt;
  return out;
}

}  // namespace meshlog
