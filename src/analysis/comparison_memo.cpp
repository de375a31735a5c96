#include "analysis/comparison_memo.hpp"

#include <cmath>

#include "util/byte_wire.hpp"
#include "util/hash.hpp"

namespace meshlog {

namespace {

std::atomic<ComparisonMemo*> g_active{nullptr};

// Every field compare_parts may read, in a fixed order.
void put_component(std::string& out, const Component& c) {
  put<uint32_t>(out, c.polygons);
  put<double>(out, c.area);
  put_doubles(out, c.centroid);
  put_doubles(out, c.axes);
  put_doubles(out, c.extents);
  put_doubles(out, c.box_center);
  put<double>(out, c.volume);
  put_doubles(out, c.bounds_min);
  put_doubles(out, c.bounds_max);
  put<uint64_t>(out, c.hash);
}


void put_comparison(std::string& out, const PartComparison& c) {
  put<uint8_t>(out, c.identical);
  put_doubles(out, c.motion.rotation);
  put_doubles(out, c.motion.translation);
  put_doubles(out, c.centre);
  put_doubles(out, c.translation);
  put_doubles(out, c.axis);
  put<double>(out, c.degrees);
  put<double>(out, c.distance);
  put<uint8_t>(out, c.same_shape);
  put_doubles(out, c.size_before);
  put_doubles(out, c.size_after);
  put<uint64_t>(out, c.regions.size());
  for (const Region& r : c.regions) {
    put_doubles(out, r.box_min);
    put_doubles(out, r.box_max);
    put_doubles(out, r.centroid);
    put<double>(out, r.area_added);
    put<double>(out, r.area_removed);
    put<double>(out, r.max_deviation);
  }
}

PartComparison get_comparison(NumberReader& r) {
  PartComparison c;
  c.identical = r.get<uint8_t>() != 0;
  c.motion.rotation = r.doubles<Eigen::Matrix3d>();
  c.motion.translation = r.doubles<Vec3>();
  c.centre = r.doubles<Vec3>();
  c.translation = r.doubles<Vec3>();
  c.axis = r.doubles<Vec3>();
  c.degrees = r.number();
  c.distance = r.number();
  c.same_shape = r.get<uint8_t>() != 0;
  c.size_before = r.doubles<Vec3>();
  c.size_after = r.doubles<Vec3>();
  const uint64_t regions = r.count(12 * 8);
  c.regions.resize(regions);
  for (Region& region : c.regions) {
    region.box_min = r.doubles<Vec3>();
    region.box_max = r.doubles<Vec3>();
    region.centroid = r.doubles<Vec3>();
    region.area_added = r.number();
    region.area_removed = r.number();
    region.max_deviation = r.number();
  }
  return c;
}

constexpr std::string_view kMagic = "MLC1";

}  // namespace

std::optional<MemoKey> memo_key(const PartSurface& before, const Component& old_part,
                                const PartSurface& after, const Component& new_part,
                                const CompareOptions& options, const Similarity& model) {
  if (before.content == 0 || after.content == 0) return std::nullopt;
  std::string in;
  in.reserve(512);
  put<uint64_t>(in, before.content);
  put<uint64_t>(in, after.content);
  put_component(in, old_part);
  put_component(in, new_part);
  put<double>(in, options.tolerance);
  put<uint8_t>(in, options.regions);
  put<uint8_t>(in, options.motion_only);
  put_doubles(in, model.rotation);
  put<double>(in, model.scale);
  put_doubles(in, model.translation);
  return MemoKey{hash_bytes(in.data(), in.size()),
                 hash_bytes(in.data(), in.size(), 0x2545f4914f6cdd1dull)};
}

std::optional<PartComparison> ComparisonMemo::find(const MemoKey& key) const {
  std::lock_guard lock(mutex_);
  auto it = entries_.find(key);
  if (it == entries_.end()) return std::nullopt;
  return it->second.value;
}

void ComparisonMemo::insert(const MemoKey& key, uint64_t after_content,
                            const PartComparison& value) {
  std::lock_guard lock(mutex_);
  entries_.emplace(key, Entry{after_content, value, true});
}

size_t ComparisonMemo::size() const {
  std::lock_guard lock(mutex_);
  return entries_.size();
}

std::optional<std::string> ComparisonMemo::encode(const std::unordered_set<uint64_t>& contents,
                                                  bool fresh_only) const {
  std::lock_guard lock(mutex_);
  std::string out(kMagic);
  uint64_t count = 0;
  bool fresh = false;
  std::string body;
  for (const auto& [key, entry] : entries_) {
    if (!contents.count(entry.after_content)) continue;
    put<uint64_t>(body, key.a);
    put<uint64_t>(body, key.b);
    put<uint64_t>(body, entry.after_content);
    put_comparison(body, entry.value);
    fresh = fresh || entry.fresh;
    ++count;
  }
  if (fresh_only && !fresh) return std::nullopt;
  put<uint64_t>(out, count);
  out += body;
  put<uint64_t>(out, hash_bytes(out.data(), out.size()));
  return out;
}

bool ComparisonMemo::decode(std::string_view bytes) {
  if (bytes.size() < kMagic.size() + 16 || !bytes.starts_with(kMagic)) return false;
  const std::string_view body = bytes.substr(0, bytes.size() - 8);
  uint64_t sum;
  std::memcpy(&sum, bytes.data() + body.size(), 8);
  if (sum != hash_bytes(body.data(), body.size())) return false;
  NumberReader r;
  r.allow_infinity = true;  // a verdict's distance may be infinite
  r.in = body.substr(kMagic.size());
  constexpr size_t kLeast = 3 * 8 + 2 + 8 * (9 + 3 * 6 + 2) + 8;  // an entry without regions
  const uint64_t n = r.count(kLeast);
  std::vector<std::pair<MemoKey, Entry>> read;
  read.reserve(n);
  for (uint64_t i = 0; i < n && r.ok; ++i) {
    MemoKey key{r.get<uint64_t>(), r.get<uint64_t>()};
    const uint64_t after = r.get<uint64_t>();
    read.push_back({key, Entry{after, get_comparison(r), false}});
  }
  if (!r.ok || !r.numbers_ok || !r.in.empty()) return false;
  std::lock_guard lock(mutex_);
  for (auto& [key, entry] : read) entries_.emplace(key, std::move(entry));
  return true;
}

UseComparisonMemo::UseComparisonMemo(ComparisonMemo* memo) : previous_(g_active.exchange(memo)) {}

UseComparisonMemo::~UseComparisonMemo() { g_active.store(previous_); }

ComparisonMemo* active_comparison_memo() { return g_active.load(); }

}  // namespace meshlog
