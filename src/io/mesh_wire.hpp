// mesh_wire: a LoadResult as bytes and back, for the pipe from the guarded importer's child.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "io/load_mesh.hpp"

namespace meshlog {

// In native byte order (both ends are the same binary), length-prefixed: "MLW1", then the counts
// and arrays of positions (3 doubles), triangles (3 uint32), triangle_names (uint32), names, format
// and error (uint32 length + bytes).
std::string encode_load_result(const LoadResult& result);

// The inverse. Nothing when the bytes are not exactly one well-formed record: every count is
// checked against the bytes left before anything is allocated, every index against its array,
// every position for finiteness. The bytes come from a process that may have been corrupted.
std::optional<LoadResult> decode_load_result(std::string_view bytes);

}  // namespace meshlog
