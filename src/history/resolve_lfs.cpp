#include "history/resolve_lfs.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "util/errors.hpp"

namespace meshlog {

void fetch_lfs_objects(const Repository& repo, const LfsStore& store,
                       const std::vector<LfsCandidate>& candidates) {
  std::vector<LfsVersion> versions;
  for (const LfsCandidate& c : candidates)
    if (c.pointer && !lfs_object_present(store, *c.pointer)) versions.push_back(c.version);
  if (versions.empty()) return;
  std::fprintf(stderr, "Fetching the Git LFS objects of %zu version%s with `git lfs fetch`\n",
               versions.size(), versions.size() == 1 ? "" : "s");
  std::string error = lfs_fetch(repo, versions);
  if (!error.empty())
    std::fprintf(stderr,
                 "warning: %s; versions whose object is still missing are marked "
                 "lfs-pointer\n",
                 error.c_str());
}

FrameBytes resolve_lfs(Bytes bytes, const LfsStore& store, bool offer_flag) {
  std::optional<LfsPointer> pointer = parse_lfs_pointer(bytes);
  if (!pointer) return FrameBytes(std::move(bytes));
  LfsObject object = read_lfs_object(store, *pointer);
  if (object.bytes) return std::move(*object.bytes);
  // The oid and size make pointers to different objects read differently (a textconv summary).
  return FrameStatus{
      FrameStatus::Kind::lfs_pointer,
      fmt::format("a Git LFS pointer (object {}…, {} bytes): {}; run `git lfs fetch` "
                  "(or `git lfs pull`) to bring it here{}",
                  pointer->oid.substr(0, 12), pointer->size, object.problem,
                  offer_flag ? ", or pass --lfs-fetch" : "")};
}

LfsStore lfs_store_here() {
  try {
    return lfs_store(open_repository("", git_environment_from_process()));
  } catch (const FatalError&) {
    return {};
  }
}

}  // namespace meshlog
