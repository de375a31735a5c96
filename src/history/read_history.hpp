// read_history: one file's versions along a walk, read from the object database, loaded and
// analysed — the Report that log, blame and check start from. Reads the repository only.
#pragma once

#include <mutex>
#include <optional>
#include <string>

#include "analysis/options.hpp"
#include "cache/keyframe_cache.hpp"
#include "git/repository.hpp"
#include "git/walk_history.hpp"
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

// Reads files that the model at `path` refers to from `commit`'s tree (never the file system),
// holding `git_lock` around libgit2.
SiblingReader tree_siblings(const Repository& repo, std::mutex& git_lock, std::string commit,
                            const std::string& path);

// "2024-03-01T12:00:00+01:00": a time in its author's own clock, as git shows it.
std::string iso_date(int64_t time, int offset_minutes);

}  // namespace meshlog
