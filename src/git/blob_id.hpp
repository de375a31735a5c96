// blob_id: git's object id of some bytes as a blob (`git hash-object`), without a repository.
#pragma once

#include <string>
#include <string_view>

namespace meshlog {

// The 40 hex digits of the blob id of `bytes`; empty when libgit2 cannot hash them.
std::string blob_id(std::string_view bytes);

}  // namespace meshlog
