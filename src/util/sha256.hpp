// sha256: the SHA-256 digest of a byte string, to check a Git LFS object against its pointer.
// libgit2 1.5 exposes only SHA-1 and OpenSSL is not a dependency, so it is written here.
#pragma once

#include <string>
#include <string_view>

namespace meshlog {

// The digest of `bytes` as 64 lowercase hex digits, the form of an LFS pointer's "oid sha256:".
std::string sha256_hex(std::string_view bytes);

}  // namespace meshlog
