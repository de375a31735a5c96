#include "util/base64.hpp"

#include <array>
#include <cstdint>

namespace meshlog {

namespace {

constexpr std::string_view kAlphabet =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
constexpr size_t kLine = 76;

constexpr std::array<int8_t, 256> kValue = [] {
  std::array<int8_t, 256> v{};
  v.fill(-1);
  for (size_t i = 0; i < kAlphabet.size(); ++i) v[uint8_t(kAlphabet[i])] = int8_t(i);
  return v;
}();

// `line` characters a line, each line ended by '\n'; 0: one line without a break.
std::string encode(std::string_view bytes, size_t line) {
  std::string out;
  const size_t chars = (bytes.size() + 2) / 3 * 4;
  out.reserve(chars + (line ? chars / line + 1 : 0));
  size_t column = 0;
  auto emit = [&](char c) {
    out += c;
    if (line && ++column == line) {
      out += '\n';
      column = 0;
    }
  };
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    uint32_t w = uint32_t(uint8_t(bytes[i])) << 16;
    if (n > 1) w |= uint32_t(uint8_t(bytes[i + 1])) << 8;
    if (n > 2) w |= uint32_t(uint8_t(bytes[i + 2]));
    emit(kAlphabet[(w >> 18) & 63]);
    emit(kAlphabet[(w >> 12) & 63]);
    emit(n > 1 ? kAlphabet[(w >> 6) & 63] : '=');
    emit(n > 2 ? kAlphabet[w & 63] : '=');
  }
  if (column != 0) out += '\n';
  return out;
}

}  // namespace

std::string base64(std::string_view bytes) { return encode(bytes, 0); }

std::string base64_lines(std::string_view bytes) { return encode(bytes, kLine); }

std::optional<std::string> base64_decode(std::string_view text) {
  std::string out;
  out.reserve(text.size() / 4 * 3);
  uint32_t w = 0;
  int have = 0, padding = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n' || (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n')) continue;
    if (c == '=') {
      if (have < 2) return std::nullopt;  // "x===" or "===="
      ++padding;
      w <<= 6;
      ++have;
    } else {
      const int8_t v = kValue[uint8_t(c)];
      if (v < 0 || padding > 0) return std::nullopt;  // data after padding
      w = (w << 6) | uint32_t(v);
      ++have;
    }
    if (have == 4) {
      out += char((w >> 16) & 0xff);
      if (padding < 2) out += char((w >> 8) & 0xff);
      if (padding < 1) out += char(w & 0xff);
      if (padding > 0) padding = 3;  // nothing may follow a padded group
      w = 0;
      have = 0;
    }
  }
  if (have != 0) return std::nullopt;
  return out;
}

}  // namespace meshlog
