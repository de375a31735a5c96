// fuzz-parse_date: parse_date on any text, as --since/--until pass it (with a fixed "now", as
// the program's clock would give: 2024-01-01T00:00:00Z). UBSan turns any signed overflow in the
// arithmetic into a finding.
#include "git/parse_date.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  (void)meshlog::parse_date(text, 1704067200);
  return 0;
}
