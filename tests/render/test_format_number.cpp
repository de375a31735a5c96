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
