// FrameStatus: whether one version of the model could be read, and why not. Every reader
// returns it (nothing throws it); the Report keeps it per frame and every renderer shows it.
#pragma once

#include <string>
#include <string_view>
#include <utility>

#include "util/bytes.hpp"

namespace meshlog {

struct FrameStatus {
  enum class Kind {
    ok,           // loaded and analysed
    unreadable,   // the reader refused the bytes, or they are over the size limit
    lfs_pointer,  // a Git LFS pointer whose object is not in the local store
    missing,      // the blob is not in the repository (a partial clone offline, a broken copy)
    symlink,      // a symbolic link, not a model file
    deleted,      // the commit removed the file
  };
  Kind kind = Kind::ok;
  std::string reason;  // one line for the user on why it is not ok; empty when ok

  bool ok() const { return kind == Kind::ok; }
  bool deleted() const { return kind == Kind::deleted; }
  // Not ok for a reason of its own (unreadable, lfs_pointer, missing, symlink), not a deletion.
  bool unreadable() const { return !ok() && !deleted(); }
};

// How text and JSON spell it: "ok", "unreadable", "lfs-pointer", "missing", "symlink",
// "deleted".
std::string_view to_string(FrameStatus::Kind kind);

// A version's bytes, or the status that says why there are none (then `bytes` is empty).
struct FrameBytes {
  FrameBytes(std::string bytes) : bytes(std::move(bytes)) {}
  FrameBytes(Bytes bytes) : bytes(std::move(bytes)) {}
  FrameBytes(FrameStatus status) : status(std::move(status)) {}
  Bytes bytes;
  FrameStatus status;
};

}  // namespace meshlog
