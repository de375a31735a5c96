// fuzz-lfs_pointer: parse_lfs_pointer on any bytes, as blob_lfs_pointer runs it on a small blob.
// Beyond "no crash": a pointer it accepts was under 1024 bytes and names a 64-digit lowercase
// hex oid.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "git/lfs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  auto pointer = meshlog::parse_lfs_pointer(bytes);
  if (pointer && (size >= 1024 || pointer->oid.size() != 64 ||
                  pointer->oid.find_first_not_of("0123456789abcdef") != std::string::npos))
    std::abort();
  return 0;
}
