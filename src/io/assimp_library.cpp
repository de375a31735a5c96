// Based on: dlopen(3) and dlsym(3); Assimp's C interface (assimp/cimport.h, assimp/cfileio.h).
#include "io/assimp_library.hpp"

#include <dlfcn.h>

#include <mutex>
#include <type_traits>

#ifndef MESHLOG_ASSIMP_LIBRARY
#define MESHLOG_ASSIMP_LIBRARY "libassimp.so.5"
#endif

namespace meshlog {

namespace {

struct Loaded {
  AssimpLibrary library;
  bool ok = false;
  std::string why;
};

Loaded load() {
  Loaded out;
  // RTLD_NOW: every symbol is bound here, not on a first call in a forked child.
  void* handle = dlopen(MESHLOG_ASSIMP_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* error = dlerror();
    out.why = std::string("the Assimp library (") + MESHLOG_ASSIMP_LIBRARY +
              ") could not be loaded: " + (error ? error : "unknown error");
    return out;
  }
  bool all = true;
  auto bind = [&](auto& slot, const char* name) {
    slot = reinterpret_cast<std::remove_reference_t<decltype(slot)>>(dlsym(handle, name));
    if (!slot && all) {
      all = false;
      out.why = std::string("the Assimp library (") + MESHLOG_ASSIMP_LIBRARY + ") has no " + name;
    }
  };
  bind(out.library.import_file, "aiImportFileEx");
  bind(out.library.release_import, "aiReleaseImport");
  bind(out.library.error_string, "aiGetErrorString");
  bind(out.library.is_extension_supported, "aiIsExtensionSupported");
  out.ok = all;  // the handle stays open for the process: the library is in use until exit
  return out;
}

}  // namespace

const AssimpLibrary* assimp_library(std::string* why) {
  static const Loaded loaded = load();
  if (!loaded.ok && why) *why = loaded.why;
  return loaded.ok ? &loaded.library : nullptr;
}

}  // namespace meshlog
