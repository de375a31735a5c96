#include "render/json_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "render/format_number.hpp"

namespace meshlog {

void JsonWriter::separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ += ", ";
    first_.back() = false;
  }
}

void JsonWriter::begin_object() {
  separate();
  out_ += '{';
  first_.push_back(true);
}

void JsonWriter::end_object() {
  out_ += '}';
  first_.pop_back();
}

void JsonWriter::begin_array() {
  separate();
  out_ += '[';
  first_.push_back(true);
}

void JsonWriter::end_array() {
  out_ += ']';
  first_.pop_back();
}

JsonWriter& JsonWriter::key(std::string_view k) {
  value(k);
  out_ += ": ";
  after_key_ = true;
  return *this;
}

// Length of the valid UTF-8 sequence starting at s[i], or 0 when the bytes there are not one.
static size_t utf8_length(std::string_view s, size_t i) {
  unsigned char c = s[i];
  size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) return 0;
  return n;
}

void JsonWriter::value(std::string_view s) {
  separate();
  out_ += '"';
  for (size_t i = 0; i < s.size(); ++i) {
    unsigned char c = s[i];
    if (c >= 0x80) {
      // Names come from files in any encoding; JSON must be UTF-8, so invalid bytes become U+FFFD.
      size_t n = utf8_length(s, i);
      if (n == 0) {
        out_ += "\\ufffd";
      } else {
        out_.append(s.substr(i, n));
        i += n - 1;
      }
      continue;
    }
    switch (c) {
      case '"': out_ += "\\\""; break;
      case '\\': out_ += "\\\\"; break;
      case '\n': out_ += "\\n"; break;
      case '\r': out_ += "\\r"; break;
      case '\t': out_ += "\\t"; break;
      default:
        if (c < 0x20) {
          out_ += fmt::format("\\u{:04x}", c);
        } else {
          out_ += char(c);
        }
    }
  }
  out_ += '"';
}

void JsonWriter::value(double d) {
  separate();
  if (!std::isfinite(d)) {
    out_ += "null";
    return;
  }
  // Shortest representation that reads back to the same double.
  out_ += fmt::format("{}", d);
}

void JsonWriter::value(double d, int exponent) {
  const double scaled = std::ldexp(d, exponent);
  if (exponent == 0 || !std::isfinite(d) || d == 0 ||
      (std::isfinite(scaled) && std::abs(scaled) >= std::numeric_limits<double>::min())) {
    value(scaled);
    return;
  }
  separate();
  out_ += format_significant(d, exponent, 17);
}

void JsonWriter::value(int64_t i) {
  separate();
  out_ += fmt::format("{}", i);
}

void JsonWriter::value(uint64_t u) {
  separate();
  out_ += fmt::format("{}", u);
}

void JsonWriter::value(bool b) {
  separate();
  out_ += b ? "true" : "false";
}

void JsonWriter::null() {
  separate();
  out_ += "null";
}

}  // namespace meshlog
