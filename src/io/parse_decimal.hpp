// parse_decimal: std::from_chars for doubles (chars_format::general) with Clinger's exact fast
// path in front, for the short decimals model files are made of.
#pragma once

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace meshlog {

// Parses a decimal number in [first, last) exactly as std::from_chars(first, last, value,
// std::chars_format::general) does: the same value, bit for bit, the same end pointer and the
// same error. Numbers of at most 19 digits whose digits w are at most 2^53 and whose decimal
// exponent e is within ±22 are computed here as w * 10^e or w / 10^-e: w and 10^|e| are both
// exact doubles, so the one IEEE multiplication or division rounds the exact quotient correctly,
// as from_chars does (Clinger 1990, "How to read floating point numbers accurately", §5). Every
// other spelling (more digits, a larger exponent, inf, nan, a malformed exponent) goes to
// from_chars. Needs IEEE double arithmetic rounding to nearest (SSE2, no -ffast-math).
// Digits past 2^53 (17 to 19 of them, as a double's round trip writes) with the same exponents
// are rounded here too, in exact integer arithmetic (wide_scaled).

// w * 10^e rounded to the nearest double (ties to even), for 2^53 < w < 2^64 and |e| <= 22.
// 10^e = 5^e 2^e with 5^22 < 2^52: w 5^e (< 2^116) for e >= 0, and floor(w 2^64 / 5^-e) with
// a sticky bit for its remainder for e < 0, are exact 128-bit integers of at least 54 bits,
// rounded to 53 here; the power of two is exact. Not inlined: in parse_decimal, its 128-bit
// division made every reader's number parse a call (ASCII STL's reading took 9% longer).
[[gnu::noinline]] inline double wide_scaled(uint64_t w, int64_t e) {
  using u128 = unsigned __int128;
  static constexpr std::array<uint64_t, 23> kFives = [] {
    std::array<uint64_t, 23> fives{1};
    for (size_t k = 1; k < fives.size(); ++k) fives[k] = 5 * fives[k - 1];
    return fives;
  }();
  u128 m;
  int shift;  // the value is m (and a bit more when sticky) times 2^shift
  bool sticky = false;
  if (e >= 0) {
    m = u128(w) * kFives[size_t(e)];
    shift = int(e);
  } else {
    const uint64_t five = kFives[size_t(-e)];
    const u128 scaled = u128(w) << 64;
    m = scaled / five;
    sticky = scaled % five != 0;
    shift = int(e) - 64;
  }
  const uint64_t high = uint64_t(m >> 64);
  const int bits = high ? 128 - std::countl_zero(high) : 64 - std::countl_zero(uint64_t(m));
  int drop = bits - 53;  // >= 1: m > 2^53
  u128 kept = m >> drop;
  const u128 rest = m & ((u128(1) << drop) - 1), half = u128(1) << (drop - 1);
  if (rest > half || (rest == half && (sticky || (kept & 1)))) ++kept;
  if (kept == (u128(1) << 53)) {  // rounded up to the next power of two
    kept >>= 1;
    ++drop;
  }
  // kept < 2^53 and the value's exponent is within ±100 here: both conversions are exact.
  return std::ldexp(double(uint64_t(kept)), drop + shift);
}

// Whether the 8 bytes in `v` (first byte lowest) are all ASCII digits: a byte below '0' sets its
// top bit when '0' is subtracted, one above '9' when 0x46 is added (the borrows and carries
// between bytes start only at a byte that is not a digit, which is caught in any case).
inline bool eight_digits(uint64_t v) {
  return (((v + 0x4646464646464646) | (v - 0x3030303030303030)) & 0x8080808080808080) == 0;
}

// The value of 8 ASCII digits in `v`, first byte lowest (most significant): pairs, then
// quadruples, then the eight combined by multiplications that each add two lanes at once.
inline uint64_t eight_digits_value(uint64_t v) {
  v -= 0x3030303030303030;
  v = v * 10 + (v >> 8);  // each even byte: its digit pair
  constexpr uint64_t kLow = 0x000000FF000000FF;
  constexpr uint64_t kPairs01 = 100 + (uint64_t{1000000} << 32);
  constexpr uint64_t kPairs23 = 1 + (uint64_t{10000} << 32);
  return (((v & kLow) * kPairs01) + (((v >> 16) & kLow) * kPairs23)) >> 32;
}

// The same for 4 bytes: whether they are digits, and their value.
inline bool four_digits(uint32_t v) {
  return (((v + 0x46464646) | (v - 0x30303030)) & 0x80808080) == 0;
}
inline uint32_t four_digits_value(uint32_t v) {
  v -= 0x30303030;
  v = v * 10 + (v >> 8);  // bytes 0 and 2: the two digit pairs
  return (v & 0xFF) * 100 + ((v >> 16) & 0xFF);
}

// Reads the digits at p into `digits` (10 * digits + each, wrapping past 19 digits, where the
// caller no longer uses it) and returns where they end.
[[gnu::always_inline]] inline const char* digits_one_by_one(const char* p, const char* last,
                                                            uint64_t& digits) {
  for (; p != last && unsigned(*p - '0') < 10; ++p) digits = 10 * digits + unsigned(*p - '0');
  return p;
}

// The same for the digits after the point: 4 at once when 4 are there, then 8 at a time, then
// one by one. Exporters write 1 to 4 decimals (the shared STL histories), 6 (Blender's OBJ) or
// up to 17 (a double's round trip). Callgrind of read_stl in snappy's cold log: 259.4M
// instructions one by one, 270.1M testing 8 first, 262.8M so; of read_obj on the first 500,000
// vertex lines of the 17-digit fixture: 722.8M one by one, 651.1M so. Before the point numbers
// have one to three digits: one by one there.
[[gnu::always_inline]] inline const char* fraction_digits(const char* p, const char* last,
                                                          uint64_t& digits) {
  if constexpr (std::endian::native == std::endian::little) {
    if (last - p >= 4) {
      uint32_t v4;
      std::memcpy(&v4, p, 4);
      if (four_digits(v4)) {
        digits = digits * 10000 + four_digits_value(v4);
        p += 4;
        while (last - p >= 8) {
          uint64_t v;
          std::memcpy(&v, p, 8);
          if (!eight_digits(v)) break;
          digits = digits * 100000000 + eight_digits_value(v);
          p += 8;
        }
      }
    }
  }
  return digits_one_by_one(p, last, digits);
}

inline std::from_chars_result parse_decimal(const char* first, const char* last, double& value) {
  static constexpr double kPowers[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                       1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                       1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  constexpr uint64_t kExact = uint64_t{1} << 53;
  const char* p = first;
  const bool negative = p != last && *p == '-';
  if (negative) ++p;
  uint64_t digits = 0;
  const char* whole = p;
  p = digits_one_by_one(p, last, digits);
  int64_t count = p - whole;  // digits read, leading zeros included
  int64_t fraction = 0;       // of which after the point
  if (p != last && *p == '.') {
    const char* after = ++p;
    p = fraction_digits(p, last, digits);
    fraction = p - after;
    count += fraction;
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
  if (simple && exponent >= -22 && exponent <= 22) {
    double v;
    if (digits <= kExact) {
      v = static_cast<double>(digits);
      v = exponent < 0 ? v / kPowers[-exponent] : v * kPowers[exponent];
    } else {
      v = wide_scaled(digits, exponent);
    }
    value = negative ? -v : v;
    return {p, std::errc()};
  }
  return std::from_chars(first, last, value, std::chars_format::general);
}

}  // namespace meshlog
