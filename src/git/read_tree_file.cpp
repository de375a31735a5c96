#include "git/read_tree_file.hpp"

#include <vector>

namespace meshlog {

std::optional<std::string> normalize_tree_path(std::string_view path) {
  auto is_separator = [](char c) { return c == '/' || c == '\\'; };
  if (!path.empty() && is_separator(path.front())) {
    return std::nullopt;
  }
  if (path.size() >= 2 && path[1] == ':') {
    return std::nullopt;  // a drive letter: absolute on Windows, never inside our tree
  }
  std::vector<std::string_view> parts;
  std::size_t begin = 0;
  while (begin <= path.size()) {
    std::size_t end = begin;
    while (end < path.size() && !is_separator(path[end])) {
      ++end;
    }
    std::string_view part = path.substr(begin, end - begin);
    if (part == "..") {
      if (parts.empty()) {
        return std::nullopt;
      }
      parts.pop_back();
    } else if (!part.empty() && part != ".") {
      parts.push_back(part);
    }
    begin = end + 1;
  }
  std::string out;
  for (std::string_view part : parts) {
    if (!out.empty()) {
      out += '/';
    }
    out += part;
  }
  return out;
}

std::optional<std::string> read_tree_file(const Repository& repo, const std::string& commit_id,
                                          std::string_view path) {
  std::optional<std::string> inside = normalize_tree_path(path);
  if (!inside || inside->empty()) {
    return std::nullopt;
  }
  git_oid oid = parse_oid(commit_id, "reading commit");
  git_commit* raw_commit = nullptr;
  check(git_commit_lookup(&raw_commit, repo.get(), &oid), "reading commit");
  CommitHandle commit(raw_commit);
  git_tree* raw_tree = nullptr;
  check(git_commit_tree(&raw_tree, commit.get()), "reading commit tree");
  TreeHandle tree(raw_tree);
  git_tree_entry* raw_entry = nullptr;
  int rc = git_tree_entry_bypath(&raw_entry, tree.get(), inside->c_str());
  if (rc == GIT_ENOTFOUND) {
    return std::nullopt;
  }
  check(rc, "looking up a file in the commit tree");
  TreeEntryHandle entry(raw_entry);
  git_filemode_t mode = git_tree_entry_filemode(entry.get());
  if (mode != GIT_FILEMODE_BLOB && mode != GIT_FILEMODE_BLOB_EXECUTABLE) {
    return std::nullopt;
  }
  git_blob* raw_blob = nullptr;
  check(git_blob_lookup(&raw_blob, repo.get(), git_tree_entry_id(entry.get())), "reading blob");
  BlobHandle blob(raw_blob);
  const auto* bytes = static_cast<const char*>(git_blob_rawcontent(blob.get()));
  return std::string(bytes, static_cast<std::size_t>(git_blob_rawsize(blob.get())));
}

}  // namespace meshlog
