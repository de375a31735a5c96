// Git LFS: recognising pointer files, reading their objects straight from the local LFS store
// (nothing is run, nothing is written), and `git lfs fetch` for exactly the objects that are
// missing there. A model stored with LFS shows up in history as a ~130-byte text pointer; when
// its object is not in the store the caller keeps the frame and marks it `lfs-pointer`.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "git/repository.hpp"

namespace meshlog {

// What a pointer file names (spec v1): the object's SHA-256 and size.
struct LfsPointer {
  std::string oid;          // 64 lowercase hex digits
  uint64_t size = 0;        // bytes of the object
  bool extensions = false;  // "ext-<n>-<name>" lines: the object is stored as the extensions
                            // left it, and only `git lfs smudge` can undo them
};

// The pointer in `bytes`: under 1024 bytes (the spec's limit), the line
// "version https://git-lfs.github.com/spec/v1" first, then "<key> <value>" lines with
// "oid sha256:<64 hex>" and "size <decimal>". nullopt for anything else (real content).
std::optional<LfsPointer> parse_lfs_pointer(std::string_view bytes);

// The pointer a blob holds, reading the blob only when its size (from the object header) is
// that of a pointer. nullopt for a larger blob or one that is not a pointer.
std::optional<LfsPointer> blob_lfs_pointer(const Repository& repo, const std::string& blob_id);

// Where git-lfs keeps the objects of a repository, in the order it looks: `lfs.storage`
// (absolute, or relative to the common git directory that linked worktrees share; default
// "lfs") + "/objects", then the store of a repository whose objects this one borrows
// (objects/info/alternates, as `git clone --reference` sets up). Directories may not exist.
struct LfsStore {
  std::vector<std::string> object_dirs;
};
LfsStore lfs_store(const Repository& repo);

// git-lfs's documented layout: <objects_dir>/<oid[0:2]>/<oid[2:4]>/<oid>.
std::string lfs_object_path(const std::string& objects_dir, const std::string& oid);

// Whether the store holds a file of the pointer's size for its oid (the content is not hashed).
bool lfs_object_present(const LfsStore& store, const LfsPointer& pointer);

// The object's bytes when a copy in the store has the pointer's size and SHA-256; otherwise
// `problem` says why not ("not in the local LFS store", or what is wrong with the copy there).
// Objects over max_bytes are refused, not read.
struct LfsObject {
  std::optional<std::string> bytes;
  std::string problem;
};
LfsObject read_lfs_object(const LfsStore& store, const LfsPointer& pointer,
                          uint64_t max_bytes = uint64_t(4) << 30);

// One version whose object is wanted: the commit and the file's path in its tree.
struct LfsVersion {
  std::string commit;  // 40 hex digits
  std::string path;    // from the top of the tree
};

struct LfsFetchOptions {
  std::string git = "git";       // the git program, looked up in PATH (tests pass a fake one)
  int timeout_ms = 3600 * 1000;  // one call may download a lot; past this the child is killed
};

// Fetches the objects of `versions` into the store with git-lfs's own download command, which
// neither installs hooks nor touches the work tree or the index:
//   git --git-dir=<dir> [--work-tree=<dir>] -c lfs.fetchrecentalways=false
//       lfs fetch --include=/<path> --exclude= <remote> <commit>...
// one call per path (at most 100 commits each). The include pattern matches that path only
// (its wildcard and list characters are replaced by '?'); the empty exclude and
// fetchrecentalways=false keep the user's fetch settings from widening or narrowing the
// download. <remote> is git-lfs's default: the current branch's remote, remote.lfsdefault, the
// only remote, or origin. No shell, no terminal prompts (GIT_TERMINAL_PROMPT=0); the child's
// output goes to our stderr. Returns "" on success, otherwise what failed.
std::string lfs_fetch(const Repository& repo, const std::vector<LfsVersion>& versions,
                      const LfsFetchOptions& options = {});

}  // namespace meshlog
