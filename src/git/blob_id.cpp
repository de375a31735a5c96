#include "git/blob_id.hpp"

#include "git/libgit2.hpp"

namespace meshlog {

std::string blob_id(std::string_view bytes) {
  Libgit2Session session;
  git_oid oid;
  char hex[GIT_OID_HEXSZ + 1] = {};
  if (git_odb_hash(&oid, bytes.data(), bytes.size(), GIT_OBJECT_BLOB) == 0)
    git_oid_tostr(hex, sizeof hex, &oid);
  return hex;
}

}  // namespace meshlog
