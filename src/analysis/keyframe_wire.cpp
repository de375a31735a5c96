#include "analysis/keyframe_wire.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "analysis/surface_pool.hpp"
#include "util/byte_wire.hpp"
#include "util/hash.hpp"

namespace meshlog {

namespace {

constexpr std::string_view kMagic = "MLK3";
constexpr uint32_t kByteOrder = 0x01020304;
// Every surface array starts at a multiple of this from the record's start (zero bytes fill the
// gap), so that a record in aligned memory (a mapped file) is used where it lies.
constexpr size_t kArrayAlign = alignof(Vec3);
static_assert(kArrayAlign % alignof(SurfaceData::Triangle) == 0);
constexpr char kZeros[kArrayAlign] = {};
constexpr size_t kTableEntry = 3 * sizeof(uint64_t);  // content, positions, triangles

uint64_t padding(uint64_t offset) {
  return (kArrayAlign - offset % kArrayAlign) % kArrayAlign;
}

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
  out.reserve(256 + key.size() + k.components.size() * 240 + k.surfaces.size() * kTableEntry);
  put<uint32_t>(out, kByteOrder);
  const size_t head_size_at = out.size();
  put<uint64_t>(out, 0);  // the head's size, set below
  put_string(out, key);
  put_string(out, stored.format);
  put_string(out, stored.warning);
  put_descriptors(out, k);
  put<uint64_t>(out, k.surfaces.size());
  for (const auto& s : k.surfaces) {
    // Where decode looks for it in the pool (the same bytes whether or not a pool made it).
    put<uint64_t>(out, s->content != 0 ? s->content : surface_content(*s));
    put<uint64_t>(out, s->positions().size());
    put<uint64_t>(out, s->triangles().size());
  }
  const uint64_t head_size = out.size() + sizeof(uint64_t);
  std::memcpy(out.data() + head_size_at, &head_size, sizeof head_size);
  put<uint64_t>(out, hash_bytes(out.data(), out.size()));
  record.runs.push_back({nullptr, 0, out.size()});
  // The surfaces' arrays stay where they are: the record refers to them.
  uint64_t offset = out.size();
  auto put_run = [&](const char* data, size_t size) {
    if (const uint64_t gap = padding(offset)) record.runs.push_back({kZeros, 0, size_t(gap)});
    record.runs.push_back({data, 0, size});
    offset += padding(offset) + size;
  };
  for (const auto& s : k.surfaces) {
    put_run(reinterpret_cast<const char*>(s->positions().data()), s->positions().size_bytes());
    put_run(reinterpret_cast<const char*>(s->triangles().data()), s->triangles().size_bytes());
  }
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

std::optional<StoredKeyframe> decode_keyframe(const RecordReader& source, std::string_view key,
                                              SurfacePool* pool) {
  // The head: its size first, then all of it, checked by its hash.
  const uint64_t size = source.size;
  constexpr size_t kFixed = kMagic.size() + sizeof(uint32_t) + sizeof(uint64_t);
  if (size < kFixed + sizeof(uint64_t)) return std::nullopt;
  std::string head(kFixed, '\0');
  if (!source.read(0, head.data(), kFixed) || !std::string_view(head).starts_with(kMagic))
    return std::nullopt;
  uint32_t order;
  uint64_t head_size;
  std::memcpy(&order, head.data() + kMagic.size(), sizeof order);
  std::memcpy(&head_size, head.data() + kMagic.size() + sizeof order, sizeof head_size);
  if (order != kByteOrder || head_size < kFixed + sizeof(uint64_t) || head_size > size)
    return std::nullopt;
  head.resize(size_t(head_size));
  if (!source.read(kFixed, head.data() + kFixed, head.size() - kFixed)) return std::nullopt;
  const std::string_view body(head.data(), head.size() - sizeof(uint64_t));
  uint64_t sum;
  std::memcpy(&sum, head.data() + body.size(), sizeof sum);
  if (sum != hash_bytes(body.data(), body.size())) return std::nullopt;

  NumberReader r;
  r.in = body.substr(kFixed);
  if (r.string() != key) return std::nullopt;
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

  // The surface table: where each array lies, every count checked against the record's size
  // before anything is allocated, and the arrays ending exactly where the record does.
  const uint64_t surfaces = r.count(kTableEntry);
  if (!r.ok || (surfaces != 0 && surfaces != n)) return std::nullopt;
  struct Entry {
    uint64_t content, positions, triangles;  // counts
    uint64_t positions_at, triangles_at;     // offsets in the record
  };
  std::vector<Entry> table(surfaces);
  uint64_t offset = head_size;
  for (uint64_t c = 0; c < surfaces; ++c) {
    Entry& e = table[c];
    e.content = r.get<uint64_t>();
    e.positions = r.get<uint64_t>();
    e.triangles = r.get<uint64_t>();
    if (!r.ok || e.triangles != k.components[c].polygons) return std::nullopt;
    const uint64_t left = size - offset;
    if (e.positions > left / sizeof(Vec3)) return std::nullopt;
    e.positions_at = offset + padding(offset);
    offset = e.positions_at + e.positions * sizeof(Vec3);
    if (offset > size || e.triangles > (size - offset) / sizeof(SurfaceData::Triangle))
      return std::nullopt;
    e.triangles_at = offset + padding(offset);
    offset = e.triangles_at + e.triangles * sizeof(SurfaceData::Triangle);
    if (offset > size) return std::nullopt;
  }
  if (!r.in.empty() || offset != size) return std::nullopt;

  // A surface the pool has, by its content hash and its counts (an unchanged part, read in
  // another version's record), is not read again.
  k.surfaces.resize(surfaces);
  std::vector<uint64_t> fresh;
  uint64_t fresh_bytes = 0;
  for (uint64_t c = 0; c < surfaces; ++c) {
    const Entry& e = table[c];
    if (pool)
      if (std::shared_ptr<const SurfaceData> known =
              pool->find(e.content, e.positions, e.triangles)) {
        k.surfaces[c] = std::move(known);
        continue;
      }
    fresh.push_back(c);
    fresh_bytes += e.positions * sizeof(Vec3) + e.triangles * sizeof(SurfaceData::Triangle);
  }
  // The new surfaces are used where they lie when they are most of the record (the memory it
  // keeps is then mostly theirs), else read into arrays of their own: a version with one part
  // changed must not keep a whole model's record alive for it.
  std::optional<Bytes> whole;
  if (!fresh.empty() && 2 * fresh_bytes >= size && source.whole) {
    whole = source.whole();
    // Surfaces may point into it only while something owns it, past this call.
    if (whole && (!whole->owner() || whole->size() != size ||
                  reinterpret_cast<uintptr_t>(whole->view().data()) % kArrayAlign != 0))
      whole.reset();
  }
  for (uint64_t c : fresh) {
    const Entry& e = table[c];
    SurfaceData s;
    if (whole) {
      const char* base = whole->view().data();
      s = SurfaceData(whole->owner(),
                      {reinterpret_cast<const Vec3*>(base + e.positions_at), size_t(e.positions)},
                      {reinterpret_cast<const SurfaceData::Triangle*>(base + e.triangles_at),
                       size_t(e.triangles)});
    } else {
      std::vector<Vec3> positions(e.positions);
      std::vector<SurfaceData::Triangle> triangles(e.triangles);
      if (!source.read(e.positions_at, positions.data(), positions.size() * sizeof(Vec3)) ||
          !source.read(e.triangles_at, triangles.data(),
                       triangles.size() * sizeof(SurfaceData::Triangle)))
        return std::nullopt;
      s = SurfaceData(std::move(positions), std::move(triangles));
    }
    // The head's hash does not cover the arrays: their content hash does.
    if (surface_content(s) != e.content) return std::nullopt;
    for (const Vec3& p : s.positions())
      if (!p.allFinite()) return std::nullopt;
    for (const auto& t : s.triangles())
      for (uint32_t v : t)
        if (v >= s.positions().size()) return std::nullopt;
    s.content = e.content;
    k.surfaces[c] =
        pool ? pool->intern(std::move(s)) : std::make_shared<const SurfaceData>(std::move(s));
  }
  return out;
}

std::optional<StoredKeyframe> decode_keyframe(std::string_view bytes, std::string_view key,
                                              SurfacePool* pool,
                                              std::shared_ptr<const void> owner) {
  RecordReader source;
  source.size = bytes.size();
  source.read = [&](uint64_t offset, void* to, size_t n) {
    if (offset > bytes.size() || n > bytes.size() - offset) return false;
    if (n) std::memcpy(to, bytes.data() + offset, n);
    return true;
  };
  if (owner) source.whole = [&]() -> std::optional<Bytes> { return Bytes(owner, bytes); };
  return decode_keyframe(source, key, pool);
}

}  // namespace meshlog
