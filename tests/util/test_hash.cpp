#include "util/hash.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <string>
#include <vector>

namespace meshlog {
namespace {

TEST_CASE("HashStream: any cut of the bytes hashes as hash_bytes of the whole", "[util]") {
  // Cuts inside a word and a block, on their boundaries, empty pieces and lengths 0-100: a
  // record written in pieces must carry the hash the reader computes over its bytes in one.
  std::mt19937 rng(5);
  for (size_t size = 0; size <= 100; ++size) {
    std::string bytes(size, '\0');
    for (char& c : bytes) c = static_cast<char>(rng());
    for (int trial = 0; trial < 20; ++trial) {
      HashStream stream;
      size_t at = 0;
      while (at < size) {
        const size_t n = std::min<size_t>(rng() % 41, size - at);
        stream.add(bytes.data() + at, n);
        at += n;
      }
      stream.add(bytes.data(), 0);
      CHECK(stream.value() == hash_bytes(bytes.data(), bytes.size()));
    }
  }
}

TEST_CASE("hash_bytes: every bit of the bytes, and their length, changes the hash", "[util]") {
  // Each lane's step is a bijection of its word, and the tail carries the length: a flipped bit
  // anywhere (in a lane's word or in the tail), or a zero byte more, gives another hash.
  std::mt19937 rng(11);
  std::string bytes(77, '\0');
  for (char& c : bytes) c = static_cast<char>(rng());
  const uint64_t whole = hash_bytes(bytes.data(), bytes.size());
  for (size_t bit = 0; bit < 8 * bytes.size(); ++bit) {
    std::string flipped = bytes;
    flipped[bit / 8] = static_cast<char>(flipped[bit / 8] ^ (1 << (bit % 8)));
    CHECK(hash_bytes(flipped.data(), flipped.size()) != whole);
  }
  const std::string zeros(100, '\0');
  std::vector<uint64_t> by_length;
  for (size_t n = 0; n <= zeros.size(); ++n) by_length.push_back(hash_bytes(zeros.data(), n));
  std::sort(by_length.begin(), by_length.end());
  CHECK(std::adjacent_find(by_length.begin(), by_length.end()) == by_length.end());
}

}  // namespace
}  // namespace meshlog
