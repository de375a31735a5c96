#include "util/hash.hpp"

#include <catch2/catch.hpp>
#include <random>
#include <string>

namespace meshlog {
namespace {

TEST_CASE("HashStream: any cut of the bytes hashes as hash_bytes of the whole", "[util]") {
  // Cuts inside a word, on word boundaries, empty pieces and lengths 0-40: a record written in
  // pieces must carry the hash the reader computes over its bytes in one.
  std::mt19937 rng(5);
  for (size_t size = 0; size <= 40; ++size) {
    std::string bytes(size, '\0');
    for (char& c : bytes) c = static_cast<char>(rng());
    for (int trial = 0; trial < 20; ++trial) {
      HashStream stream;
      size_t at = 0;
      while (at < size) {
        const size_t n = std::min<size_t>(rng() % 11, size - at);
        stream.add(bytes.data() + at, n);
        at += n;
      }
      stream.add(bytes.data(), 0);
      CHECK(stream.value() == hash_bytes(bytes.data(), bytes.size()));
    }
  }
}

TEST_CASE("hash_bytes: the values of the one-run implementation it replaced", "[util]") {
  // Computed with hash_bytes as it was before HashStream served it (b0aad57's util/hash.hpp):
  // surfaces hashed before and after the change must agree.
  const std::string ten = "abcdefghij", seventeen = "0123456789abcdefg";
  CHECK(hash_bytes(ten.data(), 0) == 0x90f8749b0fb13233ull);
  CHECK(hash_bytes(ten.data(), ten.size()) == 0xeb0a72ebe6e16ee9ull);
  CHECK(hash_bytes(seventeen.data(), seventeen.size()) == 0xae9c5aaf1e857062ull);
}

}  // namespace
}  // namespace meshlog
