#include "git/parse_date.hpp"

#include <catch2/catch.hpp>

namespace meshlog {
namespace {

constexpr int64_t kNow = 1704067200;  // 2024-01-01T00:00:00Z

TEST_CASE("parse_date: unix timestamps", "[git]") {
  CHECK(parse_date("1704067200", kNow) == 1704067200);
  CHECK(parse_date("@1704067200", kNow) == 1704067200);
  CHECK(parse_date(" @0 ", kNow) == 0);
}

TEST_CASE("parse_date: ISO-8601 with explicit zones", "[git]") {
  CHECK(parse_date("2024-01-01T00:00:00Z", kNow) == 1704067200);
  CHECK(parse_date("2024-01-01 02:00:00 +0200", kNow) == 1704067200);
  CHECK(parse_date("2024-01-01T02:00+02:00", kNow) == 1704067200);
  CHECK(parse_date("2023-12-31T19:00:00.250-05:00", kNow) == 1704067200);
  CHECK(parse_date("2024-02-29T00:00:00Z", kNow) == 1704067200 + 59 * 86400);  // leap day
  CHECK(parse_date("1970-01-01T00:00:00Z", kNow) == 0);
}

TEST_CASE("parse_date: a date without zone is local time", "[git]") {
  std::optional<int64_t> local = parse_date("2024-01-01", kNow);
  REQUIRE(local.has_value());
  // Whatever the machine's zone, local midnight is within 14 hours of UTC midnight.
  CHECK(std::abs(*local - kNow) <= 14 * 3600);
}

TEST_CASE("parse_date: relative dates count back from now", "[git]") {
  CHECK(parse_date("now", kNow) == kNow);
  CHECK(parse_date("yesterday", kNow) == kNow - 86400);
  CHECK(parse_date("2 weeks ago", kNow) == kNow - 14 * 86400);
  CHECK(parse_date("1 hour ago", kNow) == kNow - 3600);
  CHECK(parse_date("3 days ago", kNow) == kNow - 3 * 86400);
}

TEST_CASE("parse_date: rejects what it does not understand", "[git]") {
  CHECK(parse_date("", kNow) == std::nullopt);
  CHECK(parse_date("soon", kNow) == std::nullopt);
  CHECK(parse_date("2024-13-01", kNow) == std::nullopt);
  CHECK(parse_date("2024-01-01T25:00Z", kNow) == std::nullopt);
  CHECK(parse_date("2024-01-01 +99", kNow) == std::nullopt);
  CHECK(parse_date("2 fortnights ago", kNow) == std::nullopt);
  CHECK(parse_date("99999999999999999999", kNow) == std::nullopt);  // would overflow
}

}  // namespace
}  // namespace meshlog
