// fuzz-stl_ascii: the STL reader on text, as the program runs it: load_mesh on model.stl. The
// seeds and the dictionary (tests/fuzz/stl_ascii.dict) keep the mutations in the ASCII path.
#include "check_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return meshlog::fuzz::load_and_check(data, size, "model.stl");
}
