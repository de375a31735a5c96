#include "git/notes.hpp"

#include <fmt/format.h>

#include <memory>
#include <optional>

#include "util/errors.hpp"

namespace meshlog {

namespace {

using ReferenceHandle = std::unique_ptr<git_reference, Git2Free<git_reference_free>>;
using SignatureHandle = std::unique_ptr<git_signature, Git2Free<git_signature_free>>;
using TreebuilderHandle = std::unique_ptr<git_treebuilder, Git2Free<git_treebuilder_free>>;

std::string hex_of(const git_oid& oid) {
  char hex[GIT_OID_HEXSZ + 1];
  git_oid_tostr(hex, sizeof hex, &oid);
  return hex;
}

// The commit `ref` points to, or nothing when there is no such ref.
std::optional<git_oid> notes_commit(const Repository& repo, const std::string& ref) {
  git_reference* raw = nullptr;
  const int rc = git_reference_lookup(&raw, repo.get(), ref.c_str());
  if (rc == GIT_ENOTFOUND) return std::nullopt;
  check(rc, "reading the notes ref");
  ReferenceHandle handle(raw);
  git_object* peeled = nullptr;
  check(git_reference_peel(&peeled, handle.get(), GIT_OBJECT_COMMIT), "reading the notes ref");
  ObjectHandle object(peeled);
  return *git_object_id(object.get());
}

}  // namespace

std::map<std::string, std::string> read_notes(const Repository& repo, const std::string& ref) {
  std::map<std::string, std::string> notes;
  if (!notes_commit(repo, ref)) return notes;
  struct Context {
    const Repository& repo;
    std::map<std::string, std::string>& notes;
  } context{repo, notes};
  check(git_note_foreach(
            repo.get(), ref.c_str(),
            [](const git_oid* blob_id, const git_oid* annotated, void* payload) {
              auto& c = *static_cast<Context*>(payload);
              git_blob* raw = nullptr;
              if (git_blob_lookup(&raw, c.repo.get(), blob_id) != 0) return -1;
              BlobHandle blob(raw);
              c.notes[hex_of(*annotated)] =
                  std::string(static_cast<const char*>(git_blob_rawcontent(blob.get())),
                              size_t(git_blob_rawsize(blob.get())));
              return 0;
            },
            &context),
        "reading the notes");
  return notes;
}

void write_notes(const Repository& repo, const std::string& ref,
                 const std::map<std::string, std::string>& notes, const std::string& message) {
  git_treebuilder* raw_builder = nullptr;
  check(git_treebuilder_new(&raw_builder, repo.get(), nullptr), "writing the notes");
  TreebuilderHandle builder(raw_builder);
  for (const auto& [object, text] : notes) {
    git_oid blob;
    check(git_blob_create_from_buffer(&blob, repo.get(), text.data(), text.size()),
          "writing a note");
    check(git_treebuilder_insert(nullptr, builder.get(), object.c_str(), &blob,
                                 GIT_FILEMODE_BLOB),
          "writing the notes");
  }
  git_oid tree_id;
  check(git_treebuilder_write(&tree_id, builder.get()), "writing the notes");
  git_tree* raw_tree = nullptr;
  check(git_tree_lookup(&raw_tree, repo.get(), &tree_id), "writing the notes");
  TreeHandle tree(raw_tree);

  git_signature* raw_signature = nullptr;
  if (git_signature_default(&raw_signature, repo.get()) != 0)
    check(git_signature_now(&raw_signature, "git meshlog", "git-meshlog@localhost"),
          "writing the notes");
  SignatureHandle signature(raw_signature);

  const std::optional<git_oid> parent_id = notes_commit(repo, ref);
  CommitHandle parent;
  if (parent_id) {
    git_commit* raw_parent = nullptr;
    check(git_commit_lookup(&raw_parent, repo.get(), &*parent_id), "reading the notes");
    parent.reset(raw_parent);
  }
  const git_commit* parents[] = {parent.get()};
  git_oid commit_id;
  check(git_commit_create(&commit_id, repo.get(), nullptr, signature.get(), signature.get(),
                          nullptr, message.c_str(), tree.get(), parent ? 1 : 0,
                          parent ? parents : nullptr),
        "writing the notes");
  git_reference* raw_ref = nullptr;
  const int rc = git_reference_create_matching(&raw_ref, repo.get(), ref.c_str(), &commit_id,
                                               parent_id ? 1 : 0,
                                               parent_id ? &*parent_id : nullptr, message.c_str());
  if (rc != 0)
    throw fatal(fmt::format("cannot update {}: {} (did something else change it? run again)",
                            ref, git_error_last() ? git_error_last()->message : "unknown error"));
  ReferenceHandle updated(raw_ref);
}

}  // namespace meshlog
