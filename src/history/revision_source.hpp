// revision_source: a version of the model read from a commit's tree (`git show <rev>:<path>`:
// a `diff` operand, the two versions `check` compares) as a source for load_frames.
#pragma once

#include <mutex>
#include <string>

#include "git/lfs.hpp"
#include "git/read_file_at.hpp"
#include "git/repository.hpp"
#include "history/load_frames.hpp"

namespace meshlog {

// file: read_file_at's, at `path` (from the top of the tree, whose extension picks the reader).
// The source is named `name`; its bytes are `file`'s, a Git LFS pointer read from `store`
// (resolve_lfs); the files the model refers to come from the same commit's tree (tree_siblings,
// holding `git_lock`). keyed: the blob id is the source's key, so the cache may keep its
// keyframe, and a cached keyframe stands for a pointer only while its object is in `store`.
// Leave it unkeyed where two sources may share the model's blob and differ in a file it refers
// to. `repo`, `git_lock` and `store` must outlive the source.
FrameSource revision_source(const Repository& repo, std::mutex& git_lock, FileAtRevision file,
                            const std::string& path, const LfsStore& store, std::string name,
                            bool keyed);

}  // namespace meshlog
