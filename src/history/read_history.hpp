// read_history: one file's versions along a walk, read from the object database, loaded and
// analysed — the Report that log, blame and check start from. Reads the repository only.
#pragma once

#include <mutex>
#include <optional>
#include <string>

#include "analysis/options.hpp"
#include "cache/keyframe_cache.hpp"
#include "git/lfs.hpp"
#include "git/repository.hpp"
#include "git/walk_history.hpp"
#include "history/frame_status.hpp"
#include "history/report.hpp"
#include "io/load_mesh.hpp"
#include "util/progress.hpp"

namespace meshlog {

// Frames carry their commit, blob, path, author, date and subject; a commit that deleted the
// file is a frame with status deleted. Versions stored in Git LFS are read from the local LFS
// store; with lfs_fetch, the objects of the walked versions that are missing there are fetched
// first (fetch_lfs_objects). progress, when given, is told after each version. A blob over
// limits.max_bytes is an unreadable frame, refused before its bytes are read. With a cache,
// keyframes are taken from it and stored in it (load_frames).
Report read_history(const Repository& repo, const WalkOptions& walk, const AnalysisOptions& options,
                    bool lfs_fetch = false, Progress* progress = nullptr,
                    const ReadLimits& limits = {}, KeyframeCache* cache = nullptr);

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
FrameBytes resolve_lfs(std::string bytes, const LfsStore& store, bool offer_flag = true);

// The LFS store of the repository the current directory is in (GIT_DIR honoured), or no store
// outside a repository: for files handed over by git (textconv, external diff) that may be
// pointers.
LfsStore lfs_store_here();

// Reads files that the model at `path` refers to from `commit`'s tree (never the file system),
// holding `git_lock` around libgit2.
SiblingReader tree_siblings(const Repository& repo, std::mutex& git_lock, std::string commit,
                            const std::string& path);

// "2024-03-01T12:00:00+01:00": a time in its author's own clock, as git shows it.
std::string iso_date(int64_t time, int offset_minutes);

}  // namespace meshlog
