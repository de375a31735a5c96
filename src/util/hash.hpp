// hash_bytes: a fast 64-bit hash of a byte range, for telling equal surfaces apart quickly (not
// for security: nothing here is adversarial, a collision only hides a "restores" line or makes
// one comparison take the exact path).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace meshlog {

inline constexpr uint64_t kHashSeed = 0x9e3779b97f4a7c15ull;

// Eight bytes at a time, each word mixed in by multiply and xor-shift (a murmur-style finaliser).
inline uint64_t hash_bytes(const void* data, size_t size, uint64_t h = kHashSeed) {
  const auto* p = static_cast<const unsigned char*>(data);
  auto mix = [&h](uint64_t w) {
    w *= 0xff51afd7ed558ccdull;
    w ^= w >> 33;
    h = (h ^ w) * 0xc4ceb9fe1a85ec53ull;
    h ^= h >> 29;
  };
  size_t i = 0;
  for (; i + 8 <= size; i += 8) {
    uint64_t w;
    std::memcpy(&w, p + i, 8);
    mix(w);
  }
  uint64_t tail = size;  // the length, so "ab" and "ab\0" differ
  std::memcpy(&tail, p + i, size - i);
  mix(tail ^ (uint64_t(size) << 56));
  return h;
}

}  // namespace meshlog
