// read_file_at: the bytes of one file in one revision — `git show <rev>:<path>` without git.
#pragma once

#include <optional>
#include <string>

#include "git/repository.hpp"

namespace meshlog {

struct FileAtRevision {
  std::string commit_id;  // the commit the revision names (40 hex digits)
  std::string blob_id;    // the file's blob (40 hex digits)
  std::string bytes;
};

// revision: anything git_revparse_single takes that peels to a commit (HEAD, a branch, a tag,
// an id, "HEAD~2", "refs/bisect/good-…"). path: relative to the top of the tree.
// Returns nothing when the file does not exist there (or is not a regular file).
// Throws FatalError "fatal: bad revision '<revision>'" when the revision does not resolve.
std::optional<FileAtRevision> read_file_at(const Repository& repo, const std::string& revision,
                                           const std::string& path);

}  // namespace meshlog
