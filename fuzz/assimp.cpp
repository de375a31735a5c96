// fuzz-assimp: the Assimp path as the program runs it: load_mesh on a file whose extension no
// native reader takes, so the import runs in read_assimp_guarded's child process and only its
// checked reply (mesh_wire) comes back. The first byte picks the extension (dae, gltf, glb, fbx,
// 3mf, or none: content sniffing), the rest is the file. Every sibling the model asks for
// (a .gltf's .bin) is served the same 72-byte tetrahedron buffer.
//
// What is fuzzed is ours: the guard, the wire format, the parent's checks and read_assimp's
// walk of the scene. A crash or sanitizer report inside Assimp (a Debian library, not built with
// sanitizers) happens in the child and must come back as one frame's error; the parent's
// process never sees it. The limits are lower than the program's defaults (512 MiB, 5 s CPU,
// 10 s wall) so that one runaway import costs seconds of the fuzzing budget, not minutes.
#include <array>
#include <string>

#include "assimp_seeds.hpp"
#include "check_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::array<const char*, 6> names = {"model.dae", "model.gltf", "model.glb",
                                                   "model.fbx", "model.3mf",  "model"};
  static const std::string sibling = meshlog::fixtures::tetra_buffer();
  if (size == 0) return 0;
  meshlog::ReadLimits limits;
  limits.importer_memory = uint64_t{512} << 20;
  limits.importer_cpu_seconds = 5;
  limits.importer_wall_seconds = 10;
  auto siblings = [](std::string_view) -> std::optional<std::string> { return sibling; };
  return meshlog::fuzz::load_and_check(data + 1, size - 1, names[data[0] % names.size()], siblings,
                                       limits);
}
