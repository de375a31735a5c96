// Thin glue over libgit2: owning handles for every libgit2 object we use, and `check`, the one
// place a libgit2 return code becomes a FatalError carrying git_error_last()'s message.
#pragma once

#include <git2.h>

#include <memory>
#include <string>

#include "git/start_libgit2.hpp"
#include "util/errors.hpp"

namespace meshlog {

// Throws FatalError "fatal: <what>: <libgit2 message>" when rc < 0; returns rc otherwise (some
// calls return a meaningful non-negative value).
inline int check(int rc, const char* what) {
  if (rc >= 0) {
    return rc;
  }
  const git_error* error = git_error_last();
  std::string message = what;
  if (error != nullptr && error->message != nullptr) {
    message += ": ";
    message += error->message;
  }
  throw fatal(message);
}

// Parses a full 40-digit hex object id; throws FatalError "fatal: <what>: '<hex>' is not an
// object id" otherwise (git_oid_fromstrn would silently pad a short prefix with zeros).
inline git_oid parse_oid(const std::string& hex, const char* what) {
  git_oid oid;
  if (hex.size() != GIT_OID_HEXSZ || git_oid_fromstrn(&oid, hex.data(), hex.size()) < 0) {
    throw fatal(std::string(what) + ": '" + hex + "' is not an object id");
  }
  return oid;
}

// unique_ptr deleter calling libgit2's free function for that type.
template <auto Free>
struct Git2Free {
  template <typename T>
  void operator()(T* handle) const {
    Free(handle);
  }
};

using RepositoryHandle = std::unique_ptr<git_repository, Git2Free<git_repository_free>>;
using RevwalkHandle = std::unique_ptr<git_revwalk, Git2Free<git_revwalk_free>>;
using ObjectHandle = std::unique_ptr<git_object, Git2Free<git_object_free>>;
using CommitHandle = std::unique_ptr<git_commit, Git2Free<git_commit_free>>;
using TreeHandle = std::unique_ptr<git_tree, Git2Free<git_tree_free>>;
using TreeEntryHandle = std::unique_ptr<git_tree_entry, Git2Free<git_tree_entry_free>>;
using BlobHandle = std::unique_ptr<git_blob, Git2Free<git_blob_free>>;
using DiffHandle = std::unique_ptr<git_diff, Git2Free<git_diff_free>>;
using ConfigHandle = std::unique_ptr<git_config, Git2Free<git_config_free>>;
using OdbHandle = std::unique_ptr<git_odb, Git2Free<git_odb_free>>;

// Keeps libgit2 initialised while alive (libgit2 counts init/shutdown pairs, so several sessions
// may overlap). A Repository owns one, so no caller has to remember git_libgit2_init.
class Libgit2Session {
 public:
  Libgit2Session() { start_libgit2(); }
  ~Libgit2Session() { git_libgit2_shutdown(); }
  Libgit2Session(const Libgit2Session&) { git_libgit2_init(); }
  Libgit2Session& operator=(const Libgit2Session&) = default;
};

}  // namespace meshlog
