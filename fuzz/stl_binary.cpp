// fuzz-stl_binary: the STL reader on binary files, as the program runs it: load_mesh on
// model.stl. Most mutations change the length, and a length that disagrees with the facet count
// only reaches the "shorter" / padding checks; so when the header's first byte is even (the
// header is otherwise ignored) the count at byte 80 is set to what the length holds, and the
// facets themselves get fuzzed. An odd first byte ('s' of "solid" is one) leaves the input as it
// is, for the count and sniffing paths.
#include <cstring>
#include <vector>

#include "check_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<uint8_t> bytes(data, data + size);
  if (size >= 84 && bytes[0] % 2 == 0) {
    const uint32_t count = uint32_t((size - 84) / 50);
    for (int i = 0; i < 4; ++i) bytes[80 + i] = uint8_t(count >> (8 * i));
  }
  return meshlog::fuzz::load_and_check(bytes.data(), bytes.size(), "model.stl");
}
