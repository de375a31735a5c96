// fuzz-obj: the OBJ reader as the program runs it: load_mesh on a file named model.obj; and, as
// fuzz inputs are far below the size read in pieces, read_obj cut into 2, 3 and 7 pieces, which
// must give exactly the one-piece result (the same error, or the same mesh). The pieces are read
// on one thread: their result does not depend on the threads, and starting threads for every
// input would cut the executions per second twentyfold.
#include "check_mesh.hpp"
#include "io/read_obj.hpp"
#include "util/parallel.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  meshlog::set_max_threads(1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  meshlog::fuzz::load_and_check(data, size, "model.obj");
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const meshlog::LoadResult whole = meshlog::read_obj(bytes, 1);
  for (size_t pieces : {2, 3, 7}) {
    const meshlog::LoadResult cut = meshlog::read_obj(bytes, pieces);
    meshlog::fuzz::check_mesh(cut);
    if (cut.error != whole.error || cut.mesh.positions != whole.mesh.positions ||
        cut.mesh.triangles != whole.mesh.triangles ||
        cut.mesh.triangle_names != whole.mesh.triangle_names ||
        cut.mesh.names != whole.mesh.names)
      std::abort();
  }
  return 0;
}
