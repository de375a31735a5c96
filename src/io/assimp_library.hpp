// assimp_library: Assimp's C API, loaded (dlopen) on first use instead of linked.
//
// Linking Assimp made every process map and relocate it, about 7 ms of each run on the project's
// machine (bench/startup.sh), while most histories are STL, OBJ, PLY or OFF, which native readers
// take. So only a process that meets another format pays for it. The C API is used because it is
// plain symbols: the Importer classes would have to be linked.
#pragma once

#include <assimp/cfileio.h>
#include <assimp/cimport.h>

#include <string>

namespace meshlog {

// The entry points git-meshlog uses, from the library the build found (its SONAME).
struct AssimpLibrary {
  decltype(&aiImportFileEx) import_file = nullptr;
  decltype(&aiReleaseImport) release_import = nullptr;
  decltype(&aiGetErrorString) error_string = nullptr;
  decltype(&aiIsExtensionSupported) is_extension_supported = nullptr;
};

// The library, loaded by the first call (any thread; later calls wait for it and then return at
// once), or nullptr when it cannot be loaded: then `why` (when given) says what is missing, on
// one line. A process that forks an import calls this before fork(), so the child never loads a
// library itself.
const AssimpLibrary* assimp_library(std::string* why = nullptr);

}  // namespace meshlog
