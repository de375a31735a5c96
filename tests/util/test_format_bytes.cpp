#include <catch2/catch.hpp>

#include "util/format_bytes.hpp"

namespace meshlog {

TEST_CASE("format_bytes: binary units, one decimal at most", "[util]") {
  CHECK(format_bytes(100) == "100 bytes");
  CHECK(format_bytes(1536) == "1.5 KiB");
  CHECK(format_bytes(uint64_t{512} << 20) == "512 MiB");
  CHECK(format_bytes(uint64_t{2} << 30) == "2 GiB");
}

TEST_CASE("parse_bytes: git config's k, m and g suffixes", "[util]") {
  CHECK(parse_bytes("100") == 100u);
  CHECK(parse_bytes("2k") == 2048u);
  CHECK(parse_bytes("1G") == uint64_t{1} << 30);
  CHECK(parse_bytes("512m") == uint64_t{512} << 20);
  CHECK_FALSE(parse_bytes(""));
  CHECK_FALSE(parse_bytes("12 MB"));
  CHECK_FALSE(parse_bytes("-1"));
  CHECK_FALSE(parse_bytes("99999999999999999999g"));
}

}  // namespace meshlog
