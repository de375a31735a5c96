#include "render/format_number.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace meshlog {

std::string format_count(uint64_t n) {
  std::string digits = fmt::format("{}", n);
  std::string out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string format_count(uint64_t n, std::string_view singular, std::string_view plural) {
  return fmt::format("{} {}", format_count(n), n == 1 ? singular : plural);
}

std::string format_length(double x, double scale) {
  if (!std::isfinite(x)) return fmt::format("{}", x);
  bool scaled = scale > 0 && std::isfinite(scale);
  // Where fixed decimals would print 300 digits (1e300) or round everything to 0 (a model 1e-160
  // across): significant digits down to the same ten-thousandth of the model size, with an
  // exponent.
  if (std::abs(x) >= 1e15 || (scaled && scale < 1e-8)) {
    double unit = (scaled ? scale : std::abs(x)) * 1e-4;
    if (std::abs(x) < unit / 2) return "0";
    int digits = std::clamp(int(std::ceil(std::log10(std::abs(x) / unit))), 1, 17);
    return fmt::format("{:.{}g}", x, digits);
  }
  int decimals = 4;
  if (scale > 0 && std::isfinite(scale)) {
    decimals = std::clamp(int(std::ceil(-std::log10(scale * 1e-4))), 0, 12);
  }
  std::string s = fmt::format("{:.{}f}", x, decimals);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string format_vec(const Vec3& v, double scale) {
  return fmt::format("({}, {}, {})", format_length(v.x(), scale), format_length(v.y(), scale),
                     format_length(v.z(), scale));
}

}  // namespace meshlog
