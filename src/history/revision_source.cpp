#include "history/revision_source.hpp"

#include <memory>
#include <optional>

#include "history/read_history.hpp"
#include "history/resolve_lfs.hpp"

namespace meshlog {

FrameSource revision_source(const Repository& repo, std::mutex& git_lock, FileAtRevision file,
                            const std::string& path, const LfsStore& store, std::string name,
                            bool keyed) {
  FrameSource src;
  src.name = std::move(name);
  src.file_name = path;
  // The bytes are already here; libgit2 is touched only for files the model refers to.
  auto bytes = std::make_shared<const std::string>(std::move(file.bytes));
  src.read = [bytes, &store] { return resolve_lfs(*bytes, store); };
  if (keyed) {
    src.key = file.blob_id;
    src.cacheable = [bytes, &store] {
      std::optional<LfsPointer> pointer = parse_lfs_pointer(*bytes);
      return !pointer || lfs_object_present(store, *pointer);
    };
  }
  src.read_sibling = tree_siblings(repo, git_lock, file.commit_id, path);
  return src;
}

}  // namespace meshlog
