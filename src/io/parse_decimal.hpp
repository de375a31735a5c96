// parse_decimal: std::from_chars for doubles (chars_format::general) with Clinger's exact fast
// path in front, for the short decimals model files are made of.
#pragma once

#include <charconv>
#include <cstdint>

namespace meshlog {

// Parses a decimal number in [first, last) exactly as std::from_chars(first, last, value,
// std::chars_format::general) does: the same value, bit for bit, the same end pointer and the
// same error. Numbers of at most 19 digits whose digits w are at most 2^53 and whose decimal
// exponent e is within ±22 are computed here as w * 10^e or w / 10^-e: w and 10^|e| are both
// exact doubles, so the one IEEE multiplication or division rounds the exact quotient correctly,
// as from_chars does (Clinger 1990, "How to read floating point numbers accurately", §5). Every
// other spelling (more digits, a larger exponent, inf, nan, a malformed exponent) goes to
// from_chars. Needs IEEE double arithmetic rounding to nearest (SSE2, no -ffast-math).
inline std::from_chars_result parse_decimal(const char* first, const char* last, double& value) {
  static constexpr double kPowers[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  constexpr uint64_t kExact = uint64_t{1} << 53;
  const char* p = first;
  const bool negative = p != last && *p == '-';
  if (negative) ++p;
  uint64_t digits = 0;
  int64_t count = 0;     // digits read, leading zeros included
  int64_t fraction = 0;  // of which after the point
  for (; p != last && unsigned(*p - '0') < 10; ++p, ++count) digits = 10 * digits + (*p - '0');
  if (p != last && *p == '.') {
    ++p;
    for (; p != last && unsigned(*p - '0') < 10; ++p, ++count, ++fraction)
      digits = 10 * digits + (*p - '0');
  }
  int64_t exponent = 0;
  bool simple = count > 0 && count <= 19;  // 19 digits cannot overflow uint64_t
  if (simple && p != last && (*p == 'e' || *p == 'E')) {
    const char* q = p + 1;
    const bool minus = q != last && *q == '-';
    if (q != last && (*q == '-' || *q == '+')) ++q;
    int exponent_digits = 0;
    for (; q != last && unsigned(*q - '0') < 10 && exponent_digits < 4; ++q, ++exponent_digits)
      exponent = 10 * exponent + (*q - '0');
    // No digit (from_chars stops before the 'e') or more than four: not ours.
    simple = exponent_digits > 0 && (q == last || unsigned(*q - '0') >= 10);
    if (minus) exponent = -exponent;
    p = q;
  }
  exponent -= fraction;
  if (simple && digits <= kExact && exponent >= -22 && exponent <= 22) {
    double v = static_cast<double>(digits);
    v = exponent < 0 ? v / kPowers[-exponent] : v * kPowers[exponent];
    value = negative ? -v : v;
    return {p, std::errc()};
  }
  return std::from_chars(first, last, value, std::chars_format::general);
}

}  // namespace meshlog
