// text_cursor: a forward-only scanner over text model files (OBJ, ASCII STL, ASCII PLY, OFF) that
// parses numbers with std::from_chars (parse_decimal for doubles), so no iostreams, no locale and
// no copies of the input.
#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <system_error>

#include "io/parse_decimal.hpp"

namespace meshlog {

// Each byte's class, one table load per byte in the scanning loops below (they run over every
// byte of a text model, and the five comparisons of is_blank cost more than the load).
enum : uint8_t { kBlankChar = 1, kNewlineChar = 2 };
inline constexpr std::array<uint8_t, 256> kCharClass = [] {
  std::array<uint8_t, 256> table{};
  for (unsigned char c : {' ', '\t', '\r', '\f', '\v'}) table[c] = kBlankChar;
  table['\n'] = kNewlineChar;
  return table;
}();

inline uint8_t char_class(char c) {
  return kCharClass[static_cast<unsigned char>(c)];
}

// Whitespace inside a line. '\r' counts here so CRLF files read like LF files.
inline bool is_blank(char c) {
  return char_class(c) == kBlankChar;
}

// ASCII case-insensitive equality, for keywords some exporters write in upper case.
// Compared here, not with memcmp: keywords are a few bytes, and a call costs more than the loop.
inline bool equals_nocase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i] && lower(a[i]) != lower(b[i])) return false;
  return true;
}

// A position in `text` plus the 1-based number of the line it is on (for error messages).
// Invariant: begin <= p <= end.
struct TextCursor {
  const char* p;
  const char* end;
  size_t line = 1;

  explicit TextCursor(std::string_view text) : p(text.data()), end(text.data() + text.size()) {}

  bool at_end() const { return p == end; }
  size_t offset_from(const char* begin) const { return static_cast<size_t>(p - begin); }

  void skip_blanks() {
    while (p != end && is_blank(*p)) ++p;
  }

  // True when only blanks remain before the end of the line (or of the text).
  bool at_eol() {
    skip_blanks();
    return p == end || *p == '\n';
  }

  // Moves past the next '\n' (or to the end), counting the line.
  void next_line() {
    while (p != end && *p != '\n') ++p;
    if (p != end) {
      ++p;
      ++line;
    }
  }

  // Skips blanks and newlines, counting lines; `comment`, when not '\0', starts a comment that runs
  // to the end of its line.
  void skip_space(char comment = '\0') {
    while (p != end) {
      const uint8_t c = char_class(*p);
      if (c == kBlankChar) {
        ++p;
      } else if (c == kNewlineChar) {
        ++line;
        ++p;
      } else if (comment != '\0' && *p == comment) {
        while (p != end && *p != '\n') ++p;
      } else {
        break;
      }
    }
  }

  // The next run of non-blank characters on this line (empty at the end of a line).
  std::string_view word() {
    skip_blanks();
    const char* start = p;
    while (p != end && char_class(*p) == 0) ++p;
    return {start, static_cast<size_t>(p - start)};
  }

  // Skips space (counting lines) and consumes the next word when it is `want`, in any case
  // (`want` in lower case); otherwise leaves the cursor at the start of that word. The lower-case
  // spelling, which nearly every file uses, is matched in place without scanning the word first.
  [[gnu::always_inline]] bool take(std::string_view want) {
    skip_space();
    const size_t n = want.size();
    if (static_cast<size_t>(end - p) >= n && std::memcmp(p, want.data(), n) == 0 &&
        (p + n == end || char_class(p[n]) != 0)) {
      p += n;
      return true;
    }
    const char* start = p;
    if (equals_nocase(word(), want)) return true;
    p = start;
    return false;
  }

  // The rest of this line with surrounding blanks removed; leaves the cursor on the '\n'.
  std::string_view rest_of_line() {
    skip_blanks();
    const char* start = p;
    while (p != end && *p != '\n') ++p;
    const char* stop = p;
    while (stop != start && is_blank(stop[-1])) --stop;
    return {start, static_cast<size_t>(stop - start)};
  }

  // Parses a decimal number at the cursor (after blanks on this line). A leading '+' is accepted
  // because from_chars refuses it and some exporters write it. The number must end at a blank, a
  // newline, the end of the text or one of `stops` (OBJ's '/'). Non-finite values parse; callers
  // decide whether to accept them.
  bool number(double& out, std::string_view stops = {}) {
    skip_blanks();
    return number_here(out, stops);
  }

  // number() where the cursor already stands past the blanks.
  bool number_here(double& out, std::string_view stops = {}) {
    const char* q = p;
    if (q != end && *q == '+') ++q;
    auto [next, ec] = parse_decimal(q, end, out);
    if (ec != std::errc() || !ends_token(next, stops)) return false;
    p = next;
    return true;
  }

  // Parses a decimal integer (optionally signed) at the cursor, as `number` does. Up to 18
  // digits, which cannot overflow, are read here (a face corner is one of these, and a call to
  // std::from_chars for each cost more than its digits); longer ones go to from_chars, which
  // says when they do not fit.
  bool integer(int64_t& out, std::string_view stops = {}) {
    skip_blanks();
    return integer_here(out, stops);
  }

  // integer() where the cursor already stands past the blanks.
  bool integer_here(int64_t& out, std::string_view stops = {}) {
    const char* q = p;
    if (q != end && *q == '+') ++q;
    const char* digits = q != end && *q == '-' ? q + 1 : q;
    const char* next = digits;
    int64_t value = 0;
    while (next != end && next - digits < 18 && unsigned(*next - '0') < 10)
      value = 10 * value + (*next++ - '0');
    if (next == digits) return false;
    if (next != end && unsigned(*next - '0') < 10) {
      const auto [longer, ec] = std::from_chars(q, end, value);
      if (ec != std::errc()) return false;
      next = longer;
    } else if (digits != q) {
      value = -value;
    }
    if (!ends_token(next, stops)) return false;
    out = value;
    p = next;
    return true;
  }

 private:
  bool ends_token(const char* q, std::string_view stops) const {
    if (q == end || char_class(*q) != 0) return true;
    for (char stop : stops)  // a character or two: no call to memchr
      if (*q == stop) return true;
    return false;
  }
};

inline bool all_finite(double x, double y, double z) {
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
}

}  // namespace meshlog
