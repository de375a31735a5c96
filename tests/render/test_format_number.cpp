#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "render/format_number.hpp"

using namespace meshlog;

TEST_CASE("format_count: thousands separators", "[render]") {
  CHECK(format_count(0) == "0");
  CHECK(format_count(999) == "999");
  CHECK(format_count(1204) == "1,204");
  CHECK(format_count(7609539) == "7,609,539");
}

TEST_CASE("format_length: precision follows the model size, noise is hidden", "[render]") {
  // A model 10 units across prints to 1/1000 of a unit: float noise below that does not show.
  CHECK(format_length(2.50000012, 10) == "2.5");
  CHECK(format_length(-0.00001, 10) == "0");
  CHECK(format_length(1234.5678, 10) == "1234.568");
  // Millimetre models 5000 units across print whole units.
  CHECK(format_length(1234.5678, 5000) == "1234.6");
  CHECK(format_vec(Vec3(0, 0, 2.5), 10) == "(0, 0, 2.5)");
}

TEST_CASE("format_length: compact at any magnitude", "[render]") {
  // Issue 11: at 1e20 numbers printed as 300-digit integers; at 1e-160 every one as 0.
  CHECK(format_length(1.5e20, 1e20) == "1.5e+20");
  CHECK(format_length(-2.5e300, 1e300) == "-2.5e+300");
  CHECK(format_length(3.25e-160, 1e-159) == "3.25e-160");
  CHECK(format_length(1e-170, 1e-159) == "0");
  CHECK(format_length(1.2345678e20, 1e20) == "1.2346e+20");
}

TEST_CASE("format_length: numbers stored in a unit of 2^exponent print in the file's units",
          "[render]") {
  // Keyframe::unit_exponent: a model 2^-530 across is stored near 1; 1.5 stored is 1.5 · 2^-530.
  CHECK(format_length(1.5, Scale(2, -530)) == fmt::format("{:.4g}", std::ldexp(1.5, -530)));
  CHECK(format_length(0.00001, Scale(2, -530)) == "0");  // noise below the model's 1e-4
  // Past the range of a double: 1.5 · 2^2000 is 1.72219…e+602, to 1e-4 of the model's 2.
  CHECK(format_length(1.5, Scale(2, 2000)) == "1.722e+602");
  CHECK(format_significant(-1.5, 2000, 3) == "-1.72e+602");
  CHECK(format_significant(1, -1100, 4) == "7.362e-332");  // under the smallest subnormal
  CHECK(format_significant(0, 5000, 3) == "0");
}

TEST_CASE("format_area: compact at any magnitude", "[render]") {
  CHECK(format_area(1234.4, Scale(10)) == "1,234");
  CHECK(format_area(0.25, Scale(1)) == "0.25");
  // Issue 11: at 1e20 an area of 1e40 overflowed the whole-unit form.
  CHECK(format_area(1e40, Scale(1e20)) == "1e+40");
  // 2 stored at exponent 1000 is 2 · 2^2000 in file units (areas carry the exponent twice).
  CHECK(format_area(2, Scale(1, 1000)) == "2.3e+602");
}
