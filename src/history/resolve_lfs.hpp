// resolve_lfs: versions stored in Git LFS — a pointer's object read from the local LFS store in
// its place, and the objects that are missing there fetched with `git lfs fetch`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "git/lfs.hpp"
#include "git/repository.hpp"
#include "history/frame_status.hpp"

namespace meshlog {

// A version that may be stored in Git LFS: where it is, and its pointer (none when the version
// is real content).
struct LfsCandidate {
  LfsVersion version;
  std::optional<LfsPointer> pointer;
};

// Fetches the objects of the candidates that are pointers whose object is not in `store`, with
// one `git lfs fetch` per path (lfs_fetch), telling the user on stderr, and warning (not
// failing) when it cannot: the versions whose objects are still missing become lfs-pointer
// frames. Runs nothing when no object is missing.
void fetch_lfs_objects(const Repository& repo, const LfsStore& store,
                       const std::vector<LfsCandidate>& candidates);

// A version's bytes as the user means them: a Git LFS pointer is replaced by its object from
// `store` (checked against the pointer's size and SHA-256). When that cannot be, returns the
// status lfs_pointer with why and how to fetch it; `offer_flag` adds "or pass --lfs-fetch" for
// the commands that take it.
FrameBytes resolve_lfs(Bytes bytes, const LfsStore& store, bool offer_flag = true);

// The LFS store of the repository the current directory is in (GIT_DIR honoured), or no store
// outside a repository: for files handed over by git (textconv, external diff) that may be
// pointers.
LfsStore lfs_store_here();

}  // namespace meshlog
