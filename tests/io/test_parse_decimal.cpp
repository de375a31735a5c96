#include <bit>
#include <catch2/catch.hpp>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "io/parse_decimal.hpp"

namespace meshlog {
namespace {

// parse_decimal must be from_chars, bit for bit: the value, where it stops and the error.
void require_same_as_from_chars(const char* first, const char* last) {
  double fast = -12345.0, exact = -12345.0;
  const auto a = parse_decimal(first, last, fast);
  const auto b = std::from_chars(first, last, exact, std::chars_format::general);
  INFO("text: '" << std::string(first, last) << "'");
  REQUIRE(a.ec == b.ec);
  REQUIRE(a.ptr == b.ptr);
  if (a.ec == std::errc()) REQUIRE(std::bit_cast<uint64_t>(fast) == std::bit_cast<uint64_t>(exact));
}

void require_same_as_from_chars(const std::string& text) {
  require_same_as_from_chars(text.data(), text.data() + text.size());
}

TEST_CASE("parse_decimal: edge-case spellings parse as from_chars parses them", "[io]") {
  // Signs, zeros, a lone point, exponents with and without digits or signs, the limits of the
  // fast path (19 digits, 2^53, 10^±22) and just past them, values needing the slow path
  // (halfway cases, subnormals, overflow), words and trailing text.
  // clang-format off
  const std::vector<std::string> cases = {
      "0", "-0", "0.0", "-0.0", "00", "0000.0000", ".5", "-.5", "5.", "-5.", ".", "-.", "-", "",
      "+1", "1e", "1e+", "1e-", "1E5", "1e+05", "1e-05", "1.e5", ".e5", "1e0005", "1e00005",
      "1e22", "1e23", "1e-22", "1e-23", "0e999", "0e-999", "0.0e400", "9007199254740992",
      "9007199254740993", "9007199254740991.5", "1234567890123456789", "12345678901234567890",
      "0.1234567890123456789", "0.12345678901234567890", "123456789012345678e-22",
      "4503599627370496.5", "4503599627370497.5", "2.2250738585072011e-308", "4.9e-324", "1e-400",
      "1.7976931348623157e308", "1e309", "-1e309", "inf", "-inf", "nan", "infinity", "0x1p3",
      "1.5x", "1.5.3", "1,5", "1 2", "1/2/3", "3.14159265358979323846", "1e-7", "-123.456e-7",
      "17.25\\", "1e1e1", "--1", "1-", "0.3", "0.1", "0.7", "2.675", "1.005",
      "9999999999999999999", "99999999999999999.99", "8.589973e9", "1e-5e", "1ee5",
      // Past 2^53 (wide_scaled): ties, carries into the next power of two, the exponent limits.
      "9007199254740993e0", "9007199254740995", "18014398509481985", "18014398509481986",
      "18014398509481990", "0.99999999999999999", "0.999999999999999999", "9999999999999999999e-22",
      "9999999999999999999e22", "1844674407370955161.5", "0.11249999701976776",
      "-0.30000001192092896", "12345678901234567e-22", "12345678901234567e22", "1.2345678901234567e5",
  };
  // clang-format on
  for (const std::string& text : cases) require_same_as_from_chars(text);
}

TEST_CASE("parse_decimal: random decimals parse as from_chars parses them", "[io]") {
  // Random digit strings of every length around the fast path's limits, with and without a
  // point, a sign and an exponent, plus %.*g renderings of random doubles (what exporters
  // write): 400,000 inputs, each compared bit for bit.
  std::mt19937_64 rng(20261216);
  std::uniform_int_distribution<int> digit(0, 9), length(1, 24), coin(0, 1), exp(-40, 40);
  std::string text;
  for (int i = 0; i < 200000; ++i) {
    text.clear();
    if (coin(rng)) text += '-';
    const int n = length(rng);
    const int point = std::uniform_int_distribution<int>(-1, n)(rng);
    for (int d = 0; d < n; ++d) {
      if (d == point) text += '.';
      text += char('0' + digit(rng));
    }
    if (coin(rng)) {
      // One draw per statement: the order of a call's arguments is unspecified.
      const int e = exp(rng);
      text += (coin(rng) ? "e" : "E") + std::to_string(e);
    }
    require_same_as_from_chars(text);
  }
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> precision(1, 18), magnitude(-30, 30);
  char buffer[64];
  for (int i = 0; i < 200000; ++i) {
    const int exponent = magnitude(rng) * 3;
    const double v = std::ldexp(unit(rng), exponent);
    const int digits = precision(rng);
    std::snprintf(buffer, sizeof buffer, coin(rng) ? "%.*g" : "%.*f", digits, v);
    require_same_as_from_chars(buffer);
  }
}

TEST_CASE("parse_decimal: stops at the end of the range it is given", "[io]") {
  // The text goes on past `last`; the parse must not look at it.
  const std::string text = "-12.5e3";
  for (size_t n = 0; n <= text.size(); ++n)
    require_same_as_from_chars(text.data(), text.data() + n);
  double v = 0;
  const auto r = parse_decimal(text.data(), text.data() + 5, v);
  CHECK(r.ptr == text.data() + 5);
  CHECK(v == -12.5);
}

}  // namespace
}  // namespace meshlog
