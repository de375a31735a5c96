#include <catch2/catch.hpp>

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
