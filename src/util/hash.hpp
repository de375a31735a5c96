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

// Bytes that may come in pieces: after add(a), add(b), ... value() is the hash of their
// concatenation (so a record written in pieces needs no copy to be hashed). Four lanes take the
// words of each 32-byte block, one each, with one multiply per word, so four short chains run
// side by side (hash_mix on one chain was bound by its latency, about 4 GB/s, and a warm run
// checks every surface it reads); value() folds the lanes together with hash_mix, then the last
// 0-31 bytes and the length.
class HashStream {
 public:
  explicit HashStream(uint64_t seed = kHashSeed)
      : lanes_{seed, seed ^ 0x243f6a8885a308d3ull, seed ^ 0x13198a2e03707344ull,
               seed ^ 0xa4093822299f31d0ull} {}
  void add(const void* data, size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    total_ += size;
    if (held_ > 0) {  // complete the block the last piece began
      const size_t n = size < kBlock - held_ ? size : kBlock - held_;
      std::memcpy(block_ + held_, p, n);
      held_ += n;
      p += n;
      size -= n;
      if (held_ < kBlock) return;
      mix_blocks(block_, 1);
      held_ = 0;
    }
    mix_blocks(p, size / kBlock);
    p += size / kBlock * kBlock;
    size %= kBlock;
    std::memcpy(block_, p, size);
    held_ = size;
  }
  uint64_t value() const {
    uint64_t h = lanes_[0];
    for (int k = 1; k < 4; ++k) hash_mix(h, lanes_[k]);
    size_t at = 0;
    for (; at + 8 <= held_; at += 8) {
      uint64_t w;
      std::memcpy(&w, block_ + at, 8);
      hash_mix(h, w);
    }
    uint64_t tail = total_;
    std::memcpy(&tail, block_ + at, held_ - at);
    hash_mix(h, tail ^ (uint64_t(total_) << 56));
    return h;
  }

 private:
  static constexpr size_t kBlock = 32;
  // One word into a lane: a bijection of the word for any lane state (so two blocks that differ
  // in one word leave different lanes), one multiply; value() mixes the lanes fully.
  static uint64_t lane_step(uint64_t h, uint64_t w) {
    h ^= w;
    h = (h << 29) | (h >> 35);
    return h * 0x9fb21c651e98df25ull;
  }
  // The lanes are held in locals: the bytes could alias them, and a store and reload per word
  // would lengthen every chain.
  void mix_blocks(const unsigned char* p, size_t blocks) {
    uint64_t a = lanes_[0], b = lanes_[1], c = lanes_[2], d = lanes_[3];
    for (size_t i = 0; i < blocks; ++i, p += kBlock) {
      uint64_t w[4];
      std::memcpy(w, p, kBlock);
      a = lane_step(a, w[0]);
      b = lane_step(b, w[1]);
      c = lane_step(c, w[2]);
      d = lane_step(d, w[3]);
    }
    lanes_[0] = a;
    lanes_[1] = b;
    lanes_[2] = c;
    lanes_[3] = d;
  }
  uint64_t lanes_[4];
  uint64_t total_ = 0;
  unsigned char block_[kBlock] = {};
  size_t held_ = 0;
};

// The hash of one run of bytes.
inline uint64_t hash_bytes(const void* data, size_t size, uint64_t h = kHashSeed) {
  HashStream stream(h);
  stream.add(data, size);
  return stream.value();
}

}  // namespace meshlog
