#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "util/huge_pages.hpp"

namespace meshlog {
namespace {

// Whether the mapping that holds `p` is advised to take huge pages: the `hg` flag on its
// VmFlags line in /proc/self/smaps. Empty where there is no smaps (not Linux).
std::optional<bool> advised(const void* p) {
  std::ifstream smaps("/proc/self/smaps");
  if (!smaps) return std::nullopt;
  const auto at = reinterpret_cast<uintptr_t>(p);
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> begin >> dash >> end && dash == '-') {
      inside = begin <= at && at < end;
    } else if (inside && line.starts_with("VmFlags:")) {
      return (line + " ").find(" hg ") != std::string::npos;
    }
  }
  return std::nullopt;
}

constexpr size_t kBig = size_t{8} << 20;  // holds at least three whole 2 MB pages

TEST_CASE("allocate_advised: a big block is advised to take 2 MB pages", "[util]") {
  char* p = static_cast<char*>(allocate_advised(kBig));
  REQUIRE(p != nullptr);
  std::memset(p, 1, kBig);  // writable, all of it
  if (std::optional<bool> hint = advised(p + kBig / 2)) CHECK(*hint);
  std::free(p);
}

TEST_CASE("reallocate_advised: grown, the block keeps its bytes and is advised", "[util]") {
  char* p = static_cast<char*>(allocate_advised(100));
  REQUIRE(p != nullptr);
  std::memcpy(p, "model", 6);
  p = static_cast<char*>(reallocate_advised(p, kBig));
  REQUIRE(p != nullptr);
  CHECK(std::string(p) == "model");
  if (std::optional<bool> hint = advised(p + kBig / 2)) CHECK(*hint);
  std::free(p);
}

TEST_CASE("advise_huge_pages: a range without a whole 2 MB page is left as it is", "[util]") {
  std::vector<char> small(4096, 'x');
  advise_huge_pages(small.data(), small.size());  // nothing to advise, and no failure
  advise_huge_pages(nullptr, 0);
  CHECK(small[4095] == 'x');
}

TEST_CASE("operator new: a big vector is advised to take 2 MB pages", "[util]") {
  if (!kNewAdvisesHugePages) return;  // the sanitizers' own operator new
  std::vector<uint32_t> v(kBig / sizeof(uint32_t), 7);
  if (std::optional<bool> hint = advised(v.data() + v.size() / 2)) CHECK(*hint);
  CHECK(v.back() == 7);
}

}  // namespace
}  // namespace meshlog
