// read_assimp_guarded: read_assimp in a child process with memory, CPU-time and output limits, so
// that a crash or a runaway allocation in a third-party importer costs one frame, not the run.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "io/load_mesh.hpp"

namespace meshlog {

// Runs read_assimp(bytes, hint, read_sibling) in a forked child:
//   - the child's address space may grow by limits.importer_memory, its CPU time is capped at
//     limits.importer_cpu_seconds, and the parent kills it after limits.importer_wall_seconds
//     (an importer stuck without using CPU);
//   - the mesh comes back over a socket pair in the length-checked mesh_wire format, at most
//     40 bytes per triangle of limits.max_triangles; siblings are asked for over the same socket
//     and served here by read_sibling, so the child touches neither git nor the file system;
//   - the child's stdin, stdout and stderr are /dev/null, and it makes no core dump.
// A crash, abort, exhausted limit or malformed reply becomes the error, in plain words:
// "dae: the COLLADA importer crashed on this file (SIGSEGV)", "...needed more than 2 GiB...";
// in a sanitizer build, a report of ASan or UBSan in the child too ("...made a memory error or
// undefined behaviour on this file (stopped by the sanitizer)"); crash signals kill the child
// whatever handlers this process installed.
// Safe to call from several threads at once. Never throws for bad input.
LoadResult read_assimp_guarded(std::string_view bytes, std::string_view hint,
                               const SiblingReader& read_sibling, const ReadLimits& limits);

// The importer's name for an extension, as users know it: "dae" -> "COLLADA", "glb" -> "glTF";
// other extensions in upper case, "Assimp" for none.
std::string importer_name(std::string_view extension);

}  // namespace meshlog
