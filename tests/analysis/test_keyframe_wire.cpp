// keyframe_wire and ComparisonMemo's bytes: what the cache and the notes that share it hold must
// come back exactly, and anything else — cut short, a byte changed, numbers that lie — must be
// refused without a crash or an allocation sized by the bytes.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include "analysis/comparison_memo.hpp"
#include "analysis/keyframe_wire.hpp"
#include "analysis/make_keyframe.hpp"
#include "support/table_model.hpp"

using namespace meshlog;

namespace {

StoredKeyframe table_keyframe(SurfacePool& pool) {
  return {make_keyframe(test::table_model({.lamp = true}), {}, &pool), "obj", "padded"};
}

// A reader of `bytes` in memory; it adds to `*asked` (when given) the bytes it is asked for.
RecordReader memory_reader(const std::string& bytes, size_t* asked = nullptr) {
  RecordReader source;
  source.size = bytes.size();
  source.read = [&bytes, asked](uint64_t offset, void* to, size_t n) {
    if (offset > bytes.size() || n > bytes.size() - offset) return false;
    if (asked) *asked += n;
    std::memcpy(to, bytes.data() + offset, n);
    return true;
  };
  return source;
}

// An 8-aligned copy of a record, which only those who hold it keep alive.
struct AlignedRecord {
  std::shared_ptr<std::vector<uint64_t>> words;
  size_t size = 0;
  explicit AlignedRecord(const std::string& bytes)
      : words(std::make_shared<std::vector<uint64_t>>((bytes.size() + 7) / 8)), size(bytes.size()) {
    std::memcpy(words->data(), bytes.data(), bytes.size());
  }
  std::string_view view() const { return {reinterpret_cast<const char*>(words->data()), size}; }
};

// `surface` with copies of its arrays, edited by edit(positions, triangles).
template <class Edit>
std::shared_ptr<const SurfaceData> edited(const SurfaceData& surface, Edit&& edit) {
  std::vector<Vec3> positions(surface.positions().begin(), surface.positions().end());
  std::vector<SurfaceData::Triangle> triangles(surface.triangles().begin(),
                                               surface.triangles().end());
  edit(positions, triangles);
  return std::make_shared<const SurfaceData>(std::move(positions), std::move(triangles));
}

void check_same(const Keyframe& a, const Keyframe& b) {
  REQUIRE(a.components.size() == b.components.size());
  CHECK(a.names == b.names);
  CHECK(a.polygons == b.polygons);
  CHECK(a.groups == b.groups);
  CHECK(a.scale == b.scale);
  CHECK(a.geometry_hash == b.geometry_hash);
  for (size_t c = 0; c < a.components.size(); ++c) {
    const Component &x = a.components[c], &y = b.components[c];
    CHECK(x.centroid == y.centroid);
    CHECK(x.axes == y.axes);
    CHECK(x.extents == y.extents);
    CHECK(x.parent == y.parent);
    CHECK(x.group == y.group);
    CHECK(x.name == y.name);
    CHECK(x.hash == y.hash);
    const PartSurface s = a.surface(uint32_t(c)), t = b.surface(uint32_t(c));
    CHECK(
        std::equal(s.positions.begin(), s.positions.end(), t.positions.begin(), t.positions.end()));
    CHECK(
        std::equal(s.triangles.begin(), s.triangles.end(), t.triangles.begin(), t.triangles.end()));
  }
}

}  // namespace

TEST_CASE("keyframe_wire: a keyframe comes back exactly, its surfaces shared",
          "[analysis][cache]") {
  SurfacePool pool;
  const StoredKeyframe stored = table_keyframe(pool);
  const std::string bytes = encode_keyframe("key", stored);
  std::optional<StoredKeyframe> back = decode_keyframe(bytes, "key", &pool);
  REQUIRE(back);
  CHECK(back->format == "obj");
  CHECK(back->warning == "padded");
  check_same(stored.keyframe, back->keyframe);
  // Through the same pool, the decoded surfaces are the very ones already there.
  for (size_t c = 0; c < stored.keyframe.surfaces.size(); ++c) {
    CHECK(back->keyframe.surfaces[c] == stored.keyframe.surfaces[c]);
    CHECK(back->keyframe.surfaces[c]->content != 0);
  }
  CHECK(!decode_keyframe(bytes, "another key", &pool));
}

TEST_CASE("keyframe_wire: a reader reads the head and only the surfaces the pool lacks",
          "[analysis][cache]") {
  SurfacePool pool;
  const StoredKeyframe stored = table_keyframe(pool);
  const std::string bytes = encode_keyframe("key", stored);
  size_t array_bytes = 0;
  for (const auto& s : stored.keyframe.surfaces) array_bytes += s->bytes();
  size_t asked = 0;
  const RecordReader source = memory_reader(bytes, &asked);
  SurfacePool fresh;
  std::optional<StoredKeyframe> first = decode_keyframe(source, "key", &fresh);
  REQUIRE(first);
  check_same(stored.keyframe, first->keyframe);
  // Everything was new: the head and every array were read, nothing twice.
  REQUIRE(asked > array_bytes);
  CHECK(asked <= bytes.size());
  const size_t head = asked - array_bytes;
  asked = 0;
  std::optional<StoredKeyframe> second = decode_keyframe(source, "key", &fresh);
  REQUIRE(second);
  CHECK(asked == head);  // the pool had every surface: none was read
  for (size_t c = 0; c < stored.keyframe.surfaces.size(); ++c) {
    CHECK(first->keyframe.surfaces[c]->content == stored.keyframe.surfaces[c]->content);
    CHECK(second->keyframe.surfaces[c] == first->keyframe.surfaces[c]);
  }
}

TEST_CASE("keyframe_wire: a surface read is checked against its content hash",
          "[analysis][cache]") {
  // The head's hash does not cover the arrays. A record whose stored surface hashes are not
  // those of its bytes is refused wherever the bytes are read, and one whose array bytes
  // changed is refused by the same check.
  SurfacePool pool;
  const StoredKeyframe stored = table_keyframe(pool);
  Keyframe misfiled = stored.keyframe;
  for (auto& surface : misfiled.surfaces) {
    SurfaceData copy = *surface;
    copy.content = 12345;
    surface = std::make_shared<const SurfaceData>(std::move(copy));
  }
  const std::string bytes = encode_keyframe("key", {misfiled, "obj", ""});
  SurfacePool fresh;
  CHECK(!decode_keyframe(bytes, "key", &fresh));
  CHECK(!decode_keyframe(bytes, "key"));
  std::string changed = encode_keyframe("key", stored);
  changed[changed.size() - 1] ^= 1;  // the last triangle's last index
  CHECK(!decode_keyframe(changed, "key"));
}

TEST_CASE("keyframe_wire: the record in pieces is the record, its surfaces not copied",
          "[analysis][cache]") {
  // The cache writes the pieces as they are; a reader must find the bytes encode_keyframe gives.
  SurfacePool pool;
  const StoredKeyframe stored = table_keyframe(pool);
  const KeyframeRecord record = encode_keyframe_pieces("key", stored);
  std::string joined;
  for (std::string_view piece : record.pieces()) joined += piece;
  CHECK(joined == encode_keyframe("key", stored));
  REQUIRE(decode_keyframe(joined, "key"));
  const auto positions = stored.keyframe.surfaces[0]->positions();
  bool referred = false;
  for (std::string_view piece : record.pieces())
    referred |= piece.data() == reinterpret_cast<const char*>(positions.data());
  CHECK(referred);
}

TEST_CASE("keyframe_wire: a record's new surfaces are read where they lie when they are most of it",
          "[analysis][cache]") {
  SurfacePool pool;
  const StoredKeyframe stored = table_keyframe(pool);
  const std::string encoded = encode_keyframe("key", stored);
  // A copy of the record that only the decoded keyframe keeps alive.
  std::optional<AlignedRecord> record(encoded);
  const std::string_view bytes = record->view();
  auto inside = [&](const SurfaceData& s) {
    const char* p = reinterpret_cast<const char*>(s.positions().data());
    return p >= bytes.data() && p < bytes.data() + bytes.size();
  };
  std::optional<StoredKeyframe> all_new;
  {
    SurfacePool fresh;
    all_new = decode_keyframe(bytes, "key", &fresh, record->words);
  }
  REQUIRE(all_new);
  const std::weak_ptr<std::vector<uint64_t>> watch = record->words;
  record.reset();
  REQUIRE(!watch.expired());  // the keyframe keeps the record
  check_same(stored.keyframe, all_new->keyframe);
  for (const auto& s : all_new->keyframe.surfaces) CHECK(inside(*s));

  // With every part but one already in the pool, that one is copied and the record let go.
  all_new.reset();
  SurfacePool most;
  Keyframe lifted = stored.keyframe;
  lifted.surfaces[0] = edited(*lifted.surfaces[0], [](auto& positions, auto&) {
    for (Vec3& p : positions) p.z() += 1;
  });
  for (size_t c = 1; c < lifted.surfaces.size(); ++c) most.intern(SurfaceData(*lifted.surfaces[c]));
  std::optional<AlignedRecord> other(encode_keyframe("key", {lifted, "obj", ""}));
  std::optional<StoredKeyframe> one_new =
      decode_keyframe(other->view(), "key", &most, other->words);
  REQUIRE(one_new);
  const std::weak_ptr<std::vector<uint64_t>> other_watch = other->words;
  other.reset();
  CHECK(other_watch.expired());
  REQUIRE(one_new->keyframe.surfaces.size() == lifted.surfaces.size());
  CHECK(std::ranges::equal(one_new->keyframe.surfaces[0]->positions(),
                           lifted.surfaces[0]->positions()));
}

TEST_CASE("keyframe_wire: a whole record that nothing owns is copied from, not pointed into",
          "[analysis][cache]") {
  SurfacePool pool;
  const StoredKeyframe stored = table_keyframe(pool);
  const std::string bytes = encode_keyframe("key", stored);
  RecordReader source = memory_reader(bytes);
  // Its own string: gone when decode returns (the sanitizer build would see a read of it).
  source.whole = [&]() -> std::optional<Bytes> { return Bytes(std::string(bytes)); };
  std::optional<StoredKeyframe> back = decode_keyframe(source, "key");
  REQUIRE(back);
  check_same(stored.keyframe, back->keyframe);
}

TEST_CASE("keyframe_wire: cut short or changed anywhere, a record is refused",
          "[analysis][cache]") {
  SurfacePool pool;
  const StoredKeyframe stored = table_keyframe(pool);
  const std::string bytes = encode_keyframe("key", stored);
  for (size_t n = 0; n < bytes.size(); ++n) {
    INFO(n);
    REQUIRE(!decode_keyframe(std::string_view(bytes).substr(0, n), "key"));
  }
  // Only the zero bytes that align an array are never read: a change there is harmless, and
  // there are at most 7 before each array.
  size_t harmless = 0;
  for (size_t at = 0; at < bytes.size(); ++at) {
    std::string changed = bytes;
    changed[at] = char(changed[at] ^ 0x10);
    INFO(at);
    if (std::optional<StoredKeyframe> back = decode_keyframe(changed, "key")) {
      check_same(stored.keyframe, back->keyframe);
      ++harmless;
    }
  }
  CHECK(harmless <= 7 * 2 * stored.keyframe.surfaces.size());
  CHECK(!decode_keyframe(bytes + "x", "key"));
}

TEST_CASE("keyframe_wire: a well-formed record whose numbers lie is refused", "[analysis][cache]") {
  SurfacePool pool;
  const StoredKeyframe good = table_keyframe(pool);
  REQUIRE(decode_keyframe(encode_keyframe("k", good), "k"));
  auto refused = [&](auto&& spoil) {
    StoredKeyframe bad = good;
    spoil(bad.keyframe);
    return !decode_keyframe(encode_keyframe("k", bad), "k");  // the checksum is right
  };
  auto edit_surface = [](Keyframe& k, size_t c, auto&& edit) {
    k.surfaces[c] = edited(*k.surfaces[c], edit);
  };
  CHECK(refused([&](Keyframe& k) {
    edit_surface(k, 0, [](auto&, auto& triangles) { triangles[0][1] = 1u << 30; });
  }));
  CHECK(refused([&](Keyframe& k) {
    edit_surface(k, 1, [](auto& positions, auto&) {
      positions[0].x() = std::numeric_limits<double>::quiet_NaN();
    });
  }));
  CHECK(refused([&](Keyframe& k) {
    edit_surface(k, 0, [](auto&, auto& triangles) { triangles.pop_back(); });
  }));
  CHECK(refused([](Keyframe& k) { k.components[0].parent = int32_t(k.components.size()); }));
  CHECK(refused([](Keyframe& k) { k.components[0].group = k.groups; }));
  CHECK(refused([](Keyframe& k) { k.components[0].name = int32_t(k.names.size()); }));
  CHECK(refused([](Keyframe& k) { k.components[1].centroid.y() = INFINITY; }));
  CHECK(refused([](Keyframe& k) { k.polygons += 1; }));
  CHECK(refused([](Keyframe& k) { k.surfaces.pop_back(); }));
}

TEST_CASE("comparison memo: entries come back exactly, and only whole lists", "[analysis][cache]") {
  PartComparison c;
  c.motion.rotation << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  c.motion.translation = Vec3(1, 2, 3);
  c.translation = Vec3(0.5, 0, 0);
  c.degrees = 90;
  c.distance = std::numeric_limits<double>::infinity();  // a motion-only result
  c.same_shape = false;
  c.size_before = Vec3(1, 2, 3);
  c.size_after = Vec3(1, 2, 4);
  c.regions.push_back({Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(0.5, 0.5, 0.5), 2, 1, 0.25});
  ComparisonMemo memo;
  memo.insert({1, 2}, 77, c);
  memo.insert({3, 4}, 78, PartComparison{});
  CHECK(!memo.encode({77}, false).value().empty());
  const std::string bytes = memo.encode({77, 78}, true).value();

  ComparisonMemo back;
  REQUIRE(back.decode(bytes));
  CHECK(back.size() == 2);
  const PartComparison got = back.find({1, 2}).value();
  CHECK(got.motion.rotation == c.motion.rotation);
  CHECK(got.motion.translation == c.motion.translation);
  CHECK(got.degrees == 90);
  CHECK(std::isinf(got.distance));
  CHECK(!got.same_shape);
  CHECK(got.size_after == c.size_after);
  REQUIRE(got.regions.size() == 1);
  CHECK(got.regions[0].max_deviation == 0.25);
  CHECK(!back.find({1, 3}));
  // Entries read back are not new: nothing to store again.
  CHECK(!back.encode({77, 78}, true));

  for (size_t n = 0; n < bytes.size(); ++n) REQUIRE(!ComparisonMemo().decode(bytes.substr(0, n)));
  std::string changed = bytes;
  changed[changed.size() / 2] ^= 1;
  CHECK(!ComparisonMemo().decode(changed));
}

TEST_CASE("comparison memo: a key changes with anything compare_parts reads", "[analysis][cache]") {
  SurfacePool pool;
  const Keyframe k = table_keyframe(pool).keyframe;
  const PartSurface a = k.surface(0), b = k.surface(1);
  const Component &p = k.components[0], &q = k.components[1];
  const MemoKey base = memo_key(a, p, b, q, {}, {}).value();
  CHECK(memo_key(a, p, b, q, {}, {}).value() == base);
  CHECK(!(memo_key(b, p, b, q, {}, {}).value() == base));
  CHECK(!(memo_key(a, q, b, q, {}, {}).value() == base));
  CHECK(!(memo_key(a, p, b, q, {.tolerance = 1e-3}, {}).value() == base));
  CHECK(!(memo_key(a, p, b, q, {.motion_only = true}, {}).value() == base));
  Similarity turned;
  turned.scale = 2;
  CHECK(!(memo_key(a, p, b, q, {}, turned).value() == base));
  // A surface nobody hashed (not built through a pool) is not remembered.
  PartSurface unhashed = a;
  unhashed.content = 0;
  CHECK(!memo_key(unhashed, p, b, q, {}, {}));
}
