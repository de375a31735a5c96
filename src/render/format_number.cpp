#include "render/format_number.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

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

std::string format_significant(double x, int exponent, int digits) {
  const double value = std::ldexp(x, exponent);
  if (x == 0 || (std::isfinite(value) && std::abs(value) >= std::numeric_limits<double>::min()))
    return fmt::format("{:.{}g}", value, digits);
  if (!std::isfinite(x)) return fmt::format("{}", x);
  // Past the range of a double: long double's 15-bit exponent holds x · 2^exponent exactly (a
  // double's mantissa fits in its 64 bits), so the decimal digits are correctly rounded.
  static_assert(std::numeric_limits<long double>::max_exponent >= 16384);
  return fmt::format("{:.{}g}", std::ldexp(static_cast<long double>(x), exponent), digits);
}

std::string format_length(double x, const Scale& model) {
  if (!std::isfinite(x)) return fmt::format("{}", x);
  if (model.exponent != 0) {
    // Outside ordinary sizes (unit_exponent): the same ten-thousandth of the model size, taken
    // in the stored unit, where the ratio is exact.
    const double unit =
        model.size > 0 && std::isfinite(model.size) ? model.size * 1e-4 : std::abs(x) * 1e-4;
    if (std::abs(x) < unit / 2 || x == 0) return "0";
    int digits = std::clamp(int(std::ceil(std::log10(std::abs(x) / unit))), 1, 17);
    return format_significant(x, model.exponent, digits);
  }
  const double scale = model.size;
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

std::string format_area(double x, const Scale& scale) {
  const double value = std::ldexp(x, 2 * scale.exponent);
  if (value >= 100 && value < 1e15) return format_count(uint64_t(std::llround(value)));
  return format_significant(x, 2 * scale.exponent, 3);
}

std::string format_vec(const Vec3& v, const Scale& scale) {
  return fmt::format("({}, {}, {})", format_length(v.x(), scale), format_length(v.y(), scale),
                     format_length(v.z(), scale));
}

}  // namespace meshlog
