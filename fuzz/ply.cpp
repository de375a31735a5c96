// fuzz-ply: the PLY reader as the program runs it: load_mesh on a file named model.ply.
#include "check_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return meshlog::fuzz::load_and_check(data, size, "model.ply");
}
