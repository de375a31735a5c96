// Git LFS: recognising pointer files and reading their objects straight from the local LFS
// store (nothing is run, nothing is written). A model stored with LFS shows up in history as a
// ~130-byte text pointer; when its object is not in the store the caller keeps the frame and
// marks it `lfs-pointer`.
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

}  // namespace meshlog
