#include <catch2/catch.hpp>
#include <string>

#include "util/base64.hpp"

using namespace meshlog;

TEST_CASE("base64: RFC 4648's vectors, in 76-character lines", "[util]") {
  CHECK(base64_encode("") == "");
  CHECK(base64_encode("f") == "Zg==\n");
  CHECK(base64_encode("fo") == "Zm8=\n");
  CHECK(base64_encode("foo") == "Zm9v\n");
  CHECK(base64_encode("foob") == "Zm9vYg==\n");
  CHECK(base64_encode("fooba") == "Zm9vYmE=\n");
  CHECK(base64_encode("foobar") == "Zm9vYmFy\n");
  const std::string long_text = base64_encode(std::string(100, 'x'));
  CHECK(long_text.find('\n') == 76);
  for (const char* text : {"", "f", "fo", "foo", "foob", "fooba", "foobar"})
    CHECK(base64_decode(base64_encode(text)) == std::string(text));
}

TEST_CASE("base64: every byte value and length comes back", "[util]") {
  std::string bytes;
  for (int i = 0; i < 600; ++i) bytes += char(i * 37 % 256);
  for (size_t n = 0; n <= bytes.size(); n += 13)
    REQUIRE(base64_decode(base64_encode(bytes.substr(0, n))) == bytes.substr(0, n));
  std::string crlf = base64_encode(bytes);
  for (size_t at = crlf.find('\n'); at != std::string::npos; at = crlf.find('\n', at + 2))
    crlf.insert(at, "\r");
  CHECK(base64_decode(crlf) == bytes);
}

TEST_CASE("base64: anything else is refused", "[util]") {
  for (const char* bad : {"Zg=", "Z", "Zg==Zg==", "Zm9v!", "Zm9v\r", "=Zg=", "Z===", "Zm=v",
                          "Zm9v\x80"})
    CHECK(!base64_decode(bad));
}
