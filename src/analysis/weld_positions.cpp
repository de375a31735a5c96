// Based on: 3D Timeline (Doboš, Mitra, Steed 2014), §4 "Segmentation": components are found over
// shared vertices, which an STL triangle soup only has once equal positions are welded.
#include "analysis/weld_positions.hpp"

#include <bit>
#include <cassert>
#include <limits>

namespace meshlog {

namespace {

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

}  // namespace

Weld weld_positions(std::span<const Vec3> positions, size_t expected_unique) {
  assert(positions.size() < std::numeric_limits<uint32_t>::max());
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
  if (unique == positions.size()) {  // nothing to weld: the input is its own weld
    weld.remap = {};
    weld.unchanged = true;
    return weld;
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
  return weld;
}

}  // namespace meshlog
