// Based on: 3D Timeline (Doboš, Mitra, Steed 2014), §4 "Segmentation": components are found over
// shared vertices, which an STL triangle soup only has once equal positions are welded.
#include "analysis/weld_positions.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <limits>

#include "util/parallel.hpp"

namespace meshlog {

namespace {

// From this many positions on, the weld is partitioned (weld_partitioned), in buckets of about
// kBucketSize: below, one table fits in the caches and is faster (a 1.6M-triangle OBJ's 810k
// positions: 44 ms in one table, 16 ms partitioned on one core; as a soup, 4.8M: 187 and 112 ms).
constexpr size_t kPartitionedPositions = size_t{1} << 18;
constexpr size_t kBucketSize = 4096;

struct Key {
  uint64_t x, y, z;
  bool operator==(const Key&) const = default;
};

Key key_of(const Vec3& p) {
  // Adding +0.0 turns -0.0 into +0.0 and leaves every other value (NaN included) as it is.
  return {std::bit_cast<uint64_t>(p.x() + 0.0), std::bit_cast<uint64_t>(p.y() + 0.0),
          std::bit_cast<uint64_t>(p.z() + 0.0)};
}

uint64_t mix(uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return h;
}

uint64_t hash_of(const Key& k) {
  return mix(k.x ^ mix(k.y ^ mix(k.z + 0x9e3779b97f4a7c15ull)));
}

// weld.remap holds each position's first equal position (itself for a first occurrence), of
// which there are `unique`: the weld's numbering, in order of first occurrence.
void finish(Weld& weld, std::span<const Vec3> positions, size_t unique) {
  std::vector<uint32_t>& first = weld.remap;
  if (unique == positions.size()) {  // nothing to weld: the input is its own weld
    weld.remap = {};
    weld.unchanged = true;
    return;
  }
  // Number the first occurrences in order; first[i] < i for a repeat, so its number is known.
  weld.positions.reserve(unique);
  for (size_t i = 0; i < positions.size(); ++i) {
    if (first[i] == i) {
      first[i] = static_cast<uint32_t>(weld.positions.size());
      weld.positions.push_back(positions[i]);
    } else {
      first[i] = first[first[i]];
    }
  }
}

// One open-addressing table over all positions: for a mesh whose table fits in the caches.
Weld weld_in_one_table(std::span<const Vec3> positions, size_t expected_unique) {
  Weld weld;
  // Load factor <= 1/2 keeps linear probing short. The table grows with the unique positions,
  // not with #V: a soup has ~6 copies of every vertex, and memory touched is time; sized for
  // `expected_unique` from the start, an indexed mesh never rehashes.
  // A slot holds the high half of the hash beside the index of the first position with that key,
  // so most probes settle without touching the positions array.
  constexpr uint64_t kEmptySlot = ~uint64_t{0};
  size_t capacity = std::bit_ceil(std::max<size_t>(1024, 2 * expected_unique));
  std::vector<uint64_t> slots(capacity, kEmptySlot);
  const auto slot_of = [](uint64_t hash, uint32_t index) {
    return (hash & ~0xffffffffull) | index;
  };
  // first[i]: the first position equal to position i (i itself when it is the first).
  std::vector<uint32_t>& first = weld.remap;
  first.reserve(positions.size());
  size_t unique = 0;
  for (size_t i = 0; i < positions.size(); ++i) {
    const Key key = key_of(positions[i]);
    const uint64_t hash = hash_of(key);
    size_t mask = capacity - 1;
    size_t slot = hash & mask;
    while (slots[slot] != kEmptySlot &&
           !((slots[slot] >> 32) == (hash >> 32) &&
             key_of(positions[static_cast<uint32_t>(slots[slot])]) == key))
      slot = (slot + 1) & mask;
    if (slots[slot] != kEmptySlot) {
      first.push_back(static_cast<uint32_t>(slots[slot]));
      continue;
    }
    first.push_back(static_cast<uint32_t>(i));
    slots[slot] = slot_of(hash, static_cast<uint32_t>(i));
    if (2 * ++unique > capacity) {
      capacity *= 2;
      mask = capacity - 1;
      slots.assign(capacity, kEmptySlot);
      for (uint32_t j = 0; j <= i; ++j) {
        if (first[j] != j) continue;
        const uint64_t h = hash_of(key_of(positions[j]));
        size_t s = h & mask;
        while (slots[s] != kEmptySlot) s = (s + 1) & mask;
        slots[s] = slot_of(h, j);
      }
    }
  }
  finish(weld, positions, unique);
  return weld;
}

// Radix-partitioned (as a partitioned hash join): the positions go to 2^bits buckets by the top
// bits of their hash, each bucket a few thousand, and each bucket is then welded in a table of
// its own that stays in the core's cache. One table over a 1.6M-triangle OBJ's 810k positions is
// 16 MB, where every probe misses the cache. Within a bucket the positions keep their file
// order, so the first equal position found is the first in the file, whatever the threads.
Weld weld_partitioned(std::span<const Vec3> positions, size_t expected_unique) {
  Weld weld;
  const size_t n = positions.size();
  const int bits = std::clamp(static_cast<int>(std::bit_width(n / kBucketSize)), 1, 8);
  const size_t buckets = size_t{1} << bits;
  const size_t chunks = std::clamp<size_t>(max_threads(), 1, 16);
  auto chunk_begin = [&](size_t c) { return n / chunks * c + std::min(c, n % chunks); };
  auto bucket_of = [bits](uint64_t hash) { return static_cast<size_t>(hash >> (64 - bits)); };
  // counts[c * buckets + b]: positions of chunk c in bucket b, then where they go.
  std::vector<size_t> counts(chunks * buckets, 0);
  parallel_for(chunks, [&](size_t c) {
    size_t* count = counts.data() + c * buckets;
    for (size_t i = chunk_begin(c); i < chunk_begin(c + 1); ++i)
      ++count[bucket_of(hash_of(key_of(positions[i])))];
  });
  std::vector<size_t> bucket_begin(buckets + 1, 0);
  for (size_t b = 0, at = 0; b < buckets; ++b) {
    bucket_begin[b] = at;
    for (size_t c = 0; c < chunks; ++c) {
      const size_t count = counts[c * buckets + b];
      counts[c * buckets + b] = at;
      at += count;
    }
    bucket_begin[b + 1] = at;
  }
  struct Slot {
    uint64_t hash;
    uint32_t index;
  };
  // One block (with a mapping of its own, given back when freed; two smaller ones stayed in the
  // heap and raised the big history's peak).
  std::vector<Slot> entries(n);
  // The hashes are taken again rather than kept from the count: another n words would raise the
  // peak, and the positions are read in order either way.
  parallel_for(chunks, [&](size_t c) {
    size_t* next = counts.data() + c * buckets;
    for (size_t i = chunk_begin(c); i < chunk_begin(c + 1); ++i) {
      const uint64_t hash = hash_of(key_of(positions[i]));
      const size_t at = next[bucket_of(hash)]++;
      entries[at] = {hash, static_cast<uint32_t>(i)};
    }
  });
  // first[i]: the first position equal to position i (i itself when it is the first), by
  // their 64-bit hashes here: a slot keeps the hash and the index, so a bucket's weld reads no
  // position (a soup's would each be a cache miss) and the keys are checked after, in file order.
  std::vector<uint32_t>& first = weld.remap;
  first.resize(n);
  std::vector<size_t> unique(chunks, 0);
  constexpr uint32_t kEmpty = std::numeric_limits<uint32_t>::max();
  const double share = std::clamp(double(expected_unique) / double(n), 1.0 / 64, 1.0);
  parallel_for(chunks, [&](size_t c) {
    std::vector<Slot> slots;
    size_t found = 0;  // first occurrences, counted here (unique[c] shares a cache line)
    for (size_t b = buckets * c / chunks; b < buckets * (c + 1) / chunks; ++b) {
      const size_t begin = bucket_begin[b], end = bucket_begin[b + 1];
      // Sized for the bucket's share of `expected_unique`, doubled at half full.
      size_t capacity = std::bit_ceil(std::max<size_t>(16, 2 * (end - begin) * share)), filled = 0;
      slots.assign(capacity, {0, kEmpty});
      auto place = [&](const Slot& slot) {
        size_t at = slot.hash & (capacity - 1);
        while (slots[at].index != kEmpty) at = (at + 1) & (capacity - 1);
        slots[at] = slot;
      };
      for (size_t e = begin; e < end; ++e) {
        const uint64_t hash = entries[e].hash;
        const uint32_t i = entries[e].index;
        size_t at = hash & (capacity - 1);
        while (slots[at].index != kEmpty && slots[at].hash != hash) at = (at + 1) & (capacity - 1);
        if (slots[at].index != kEmpty) {
          first[i] = slots[at].index;
          continue;
        }
        first[i] = i;
        slots[at] = {hash, i};
        ++found;
        if (2 * ++filled > capacity) {
          std::vector<Slot> old = std::move(slots);
          capacity *= 2;
          slots.assign(capacity, {0, kEmpty});
          for (const Slot& slot : old)
            if (slot.index != kEmpty) place(slot);
        }
      }
    }
    unique[c] = found;
  });
  entries = {};
  // Equal hashes of different keys (about n^2 / 2^65 likely): the exact weld instead. A soup's
  // repeats are near their first occurrence in the file, so this pass mostly hits the cache.
  std::vector<uint8_t> collided(chunks, 0);
  parallel_for(chunks, [&](size_t c) {
    for (size_t i = chunk_begin(c); i < chunk_begin(c + 1); ++i)
      if (first[i] != i && !(key_of(positions[first[i]]) == key_of(positions[i]))) {
        collided[c] = 1;
        return;
      }
  });
  if (std::find(collided.begin(), collided.end(), 1) != collided.end())
    return weld_in_one_table(positions, expected_unique);
  size_t total = 0;
  for (size_t u : unique) total += u;
  finish(weld, positions, total);
  return weld;
}

}  // namespace

Weld weld_positions(std::span<const Vec3> positions, size_t expected_unique) {
  assert(positions.size() < std::numeric_limits<uint32_t>::max());
  return positions.size() >= kPartitionedPositions ? weld_partitioned(positions, expected_unique)
                                                   : weld_in_one_table(positions, expected_unique);
}

}  // namespace meshlog
