// fuzz-off: the OFF reader as the program runs it: load_mesh on a file named model.off.
#include "check_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return meshlog::fuzz::load_and_check(data, size, "model.off");
}
