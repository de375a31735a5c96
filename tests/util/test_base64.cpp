// base64: the test vectors of RFC 4648 §10, and bytes that are not text.
#include <catch2/catch.hpp>

#include "util/base64.hpp"

using meshlog::base64;

TEST_CASE("base64: the RFC 4648 test vectors", "[util]") {
  CHECK(base64("") == "");
  CHECK(base64("f") == "Zg==");
  CHECK(base64("fo") == "Zm8=");
  CHECK(base64("foo") == "Zm9v");
  CHECK(base64("foob") == "Zm9vYg==");
  CHECK(base64("fooba") == "Zm9vYmE=");
  CHECK(base64("foobar") == "Zm9vYmFy");
}

TEST_CASE("base64: every bit of high and zero bytes", "[util]") {
  CHECK(base64(std::string("\xff\xff\xff", 3)) == "////");
  CHECK(base64(std::string("\0\0\0", 3)) == "AAAA");
  CHECK(base64(std::string("\xfb\xff", 2)) == "+/8=");
}
