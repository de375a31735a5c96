#include "git/read_file_at.hpp"

namespace meshlog {

static std::string hex(const git_oid* oid) {
  char buf[GIT_OID_HEXSZ + 1];
  git_oid_tostr(buf, sizeof buf, oid);
  return buf;
}

std::optional<FileAtRevision> read_file_at(const Repository& repo, const std::string& revision,
                                           const std::string& path) {
  git_object* raw = nullptr;
  if (git_revparse_single(&raw, repo.get(), revision.c_str()) < 0) {
    throw fatal("bad revision '" + revision + "'");
  }
  ObjectHandle object(raw);
  git_object* peeled = nullptr;
  if (git_object_peel(&peeled, object.get(), GIT_OBJECT_COMMIT) < 0) {
    throw fatal("'" + revision + "' is not a commit");
  }
  ObjectHandle commit_object(peeled);
  auto* commit = reinterpret_cast<git_commit*>(commit_object.get());
  git_tree* tree_raw = nullptr;
  check(git_commit_tree(&tree_raw, commit), "reading a commit's tree");
  TreeHandle tree(tree_raw);
  git_tree_entry* entry_raw = nullptr;
  if (path.empty() || git_tree_entry_bypath(&entry_raw, tree.get(), path.c_str()) < 0) {
    return std::nullopt;
  }
  TreeEntryHandle entry(entry_raw);
  git_filemode_t mode = git_tree_entry_filemode(entry.get());
  if (mode != GIT_FILEMODE_BLOB && mode != GIT_FILEMODE_BLOB_EXECUTABLE) return std::nullopt;
  git_blob* blob_raw = nullptr;
  check(git_blob_lookup(&blob_raw, repo.get(), git_tree_entry_id(entry.get())), "reading a blob");
  BlobHandle blob(blob_raw);
  FileAtRevision out;
  out.commit_id = hex(git_commit_id(commit));
  out.blob_id = hex(git_tree_entry_id(entry.get()));
  const auto* bytes = static_cast<const char*>(git_blob_rawcontent(blob.get()));
  out.bytes.assign(bytes, static_cast<size_t>(git_blob_rawsize(blob.get())));
  return out;
}

}  // namespace meshlog
