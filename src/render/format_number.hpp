// Number formatting shared by the text renderers.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "history/scale.hpp"
#include "io/mesh.hpp"

namespace meshlog {

// x · 2^exponent to `digits` significant digits in the %g style ("1.5e+20", "3.25e-160"), also
// where that value is past the range of a double (an area of a model 1e300 across is 1e600);
// the digits are correctly rounded from the exact value.
std::string format_significant(double x, int exponent, int digits);

// 1204 -> "1,204".
std::string format_count(uint64_t n);

// format_count with the noun after it, singular for exactly one: "1 part", "1,204 parts".
std::string format_count(uint64_t n, std::string_view singular, std::string_view plural);

// A length printed to a precision relative to the model size `scale` (a ten-thousandth of it), with
// trailing zeros dropped, so that float noise does not show: 2.50000012 -> "2.5". "-0" prints "0".
// At magnitudes fixed decimals cannot carry (|x| >= 1e15, or a model under 1e-8 across), the same
// precision in significant digits with an exponent: 1.5e+20, 3.25e-160.
// `x` and `scale` in the stored unit (Scale::exponent), printed in the file's units.
std::string format_length(double x, const Scale& scale);

// An area in the stored unit (Scale::exponent, squared), printed in the file's units: whole units
// from 100 to 1e15 (with thousands separators), else three significant digits ("0.25", "3e+40").
std::string format_area(double x, const Scale& scale);

// "(x, y, z)" with format_length.
std::string format_vec(const Vec3& v, const Scale& scale);

}  // namespace meshlog
