#include "git/read_blob.hpp"

namespace meshlog {

std::string read_blob(const Repository& repo, const std::string& blob_id) {
  git_oid oid = parse_oid(blob_id, "reading blob");
  git_blob* raw = nullptr;
  check(git_blob_lookup(&raw, repo.get(), &oid), "reading blob");
  BlobHandle blob(raw);
  const auto* bytes = static_cast<const char*>(git_blob_rawcontent(blob.get()));
  return std::string(bytes, static_cast<std::size_t>(git_blob_rawsize(blob.get())));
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
