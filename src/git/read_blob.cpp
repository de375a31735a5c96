#include "git/read_blob.hpp"

#include <memory>

namespace meshlog {

Bytes read_blob(const Repository& repo, const std::string& blob_id) {
  git_oid oid = parse_oid(blob_id, "reading blob");
  git_blob* raw = nullptr;
  check(git_blob_lookup(&raw, repo.get(), &oid), "reading blob");
  BlobHandle blob(raw);
  const std::string_view bytes(static_cast<const char*>(git_blob_rawcontent(blob.get())),
                               static_cast<std::size_t>(git_blob_rawsize(blob.get())));
  return Bytes(std::shared_ptr<const git_blob>(blob.release(), git_blob_free), bytes);
}

uint64_t blob_size(const Repository& repo, const std::string& blob_id) {
  git_oid oid = parse_oid(blob_id, "reading blob");
  git_odb* raw = nullptr;
  check(git_repository_odb(&raw, repo.get()), "reading blob");
  OdbHandle odb(raw);
  size_t size = 0;
  git_object_t type = GIT_OBJECT_INVALID;
  check(git_odb_read_header(&size, &type, odb.get(), &oid), "reading blob");
  return size;
}

}  // namespace meshlog
