// hash_bytes: a fast 64-bit hash of a byte range, for telling equal surfaces apart quickly (not
// for security: nothing here is adversarial, a collision only hides a "restores" line or makes
// one comparison take the exact path).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace meshlog {

inline constexpr uint64_t kHashSeed = 0x9e3779b97f4a7c15ull;

// One word into the hash: multiply and xor-shift (a murmur-style finaliser).
inline void hash_mix(uint64_t& h, uint64_t w) {
  w *= 0xff51afd7ed558ccdull;
  w ^= w >> 33;
  h = (h ^ w) * 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 29;
}

// Bytes that may come in pieces, eight at a time, each word mixed in by hash_mix, then the last
// 0-7 bytes with the length: after add(a), add(b), ... value() is the hash of their
// concatenation (so a record written in pieces needs no copy to be hashed).
class HashStream {
 public:
  explicit HashStream(uint64_t seed = kHashSeed) : h_(seed) {}
  void add(const void* data, size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    total_ += size;
    if (held_ > 0) {  // complete the word the last piece began
      const size_t n = size < 8 - held_ ? size : 8 - held_;
      std::memcpy(word_ + held_, p, n);
      held_ += n;
      p += n;
      size -= n;
      if (held_ < 8) return;
      uint64_t w;
      std::memcpy(&w, word_, 8);
      hash_mix(h_, w);
      held_ = 0;
    }
    for (; size >= 8; p += 8, size -= 8) {
      uint64_t w;
      std::memcpy(&w, p, 8);
      hash_mix(h_, w);
    }
    std::memcpy(word_, p, size);
    held_ = size;
  }
  uint64_t value() const {
    uint64_t h = h_;
    uint64_t tail = total_;
    std::memcpy(&tail, word_, held_);
    hash_mix(h, tail ^ (uint64_t(total_) << 56));
    return h;
  }

 private:
  uint64_t h_;
  uint64_t total_ = 0;
  unsigned char word_[8] = {};
  size_t held_ = 0;
};

// The hash of one run of bytes.
inline uint64_t hash_bytes(const void* data, size_t size, uint64_t h = kHashSeed) {
  HashStream stream(h);
  stream.add(data, size);
  return stream.value();
}

}  // namespace meshlog
