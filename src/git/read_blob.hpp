// The bytes of one blob. Versions that share a blob id (a revert, a pure rename) share bytes, so
// callers cache by blob id and call this once per distinct id.
#pragma once

#include <cstdint>
#include <string>

#include "git/repository.hpp"
#include "util/bytes.hpp"

namespace meshlog {

// blob_id: 40 hex digits naming a blob in repo (Version::blob_id, never empty).
// Throws FatalError when the id is malformed or the object is missing or not a blob.
// The bytes are libgit2's own buffer, kept alive by the result (not copied: a big model would be
// held twice while copied); it may be dropped on any thread.
Bytes read_blob(const Repository& repo, const std::string& blob_id);

// The size of the blob in bytes, from the object header alone (nothing is inflated), so that a
// blob over the size limit is refused before it is read. Throws like read_blob.
uint64_t blob_size(const Repository& repo, const std::string& blob_id);

}  // namespace meshlog
