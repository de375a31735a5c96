// base64: the test vectors of RFC 4648 §10, bytes that are not text, and what decoding refuses.
#include <catch2/catch.hpp>
#include <string>

#include "util/base64.hpp"

using namespace meshlog;

TEST_CASE("base64: the RFC 4648 test vectors", "[util]") {
  CHECK(base64("") == "");
  CHECK(base64("f") == "Zg==");
  CHECK(base64("fo") == "Zm8=");
  CHECK(base64("foo") == "Zm9v");
  CHECK(base64("foob") == "Zm9vYg==");
  CHECK(base64("fooba") == "Zm9vYmE=");
  CHECK(base64("foobar") == "Zm9vYmFy");
  CHECK(base64_lines("foobar") == "Zm9vYmFy\n");
  CHECK(base64_lines("") == "");
}

TEST_CASE("base64: every bit of high and zero bytes", "[util]") {
  CHECK(base64(std::string("\xff\xff\xff", 3)) == "////");
  CHECK(base64(std::string("\0\0\0", 3)) == "AAAA");
  CHECK(base64(std::string("\xfb\xff", 2)) == "+/8=");
}

TEST_CASE("base64: lines of 76, and every byte value and length comes back", "[util]") {
  const std::string long_text = base64_lines(std::string(100, 'x'));
  CHECK(long_text.find('\n') == 76);
  CHECK(base64(std::string(100, 'x')).find('\n') == std::string::npos);
  std::string bytes;
  for (int i = 0; i < 600; ++i) bytes += char(i * 37 % 256);
  for (size_t n = 0; n <= bytes.size(); n += 13) {
    REQUIRE(base64_decode(base64_lines(bytes.substr(0, n))) == bytes.substr(0, n));
    REQUIRE(base64_decode(base64(bytes.substr(0, n))) == bytes.substr(0, n));
  }
  std::string crlf = base64_lines(bytes);
  for (size_t at = crlf.find('\n'); at != std::string::npos; at = crlf.find('\n', at + 2))
    crlf.insert(at, "\r");
  CHECK(base64_decode(crlf) == bytes);
}

TEST_CASE("base64: anything else is refused", "[util]") {
  for (const char* bad : {"Zg=", "Z", "Zg==Zg==", "Zm9v!", "Zm9v\r", "=Zg=", "Z===", "Zm=v",
                          "Zm9v\x80"})
    CHECK(!base64_decode(bad));
}
