// walk_history: the versions of one file along a revision range, like
// `git log --follow [--first-parent | --full-history] -- <path>`, with each version's parents in
// the history graph, as the keyframes the analysis consumes. Reads the repository only; never
// writes to it (no HEAD, index or ref is touched). A shallow clone's history ends at its shallow
// commits (.git/shallow), as in git.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "git/repository.hpp"

namespace meshlog {

enum class VersionKind {
  changed,  // the file's blob differs from the first parent's (this includes an addition)
  deleted,  // the commit removes the file: it ends a segment, blob_id is empty
  renamed,  // the commit moved the file (renamed_from is set); the blob may also have changed
};
const char* to_string(VersionKind kind);  // "changed", "deleted", "renamed"

struct Version {
  std::string commit_id;  // 40 hex digits
  std::string short_id;   // unique abbreviation, at least core.abbrev (7) digits
  std::string author_name;
  std::string author_email;
  int64_t author_time = 0;   // unix seconds
  int author_offset = 0;     // minutes east of UTC, as written by the author
  int64_t commit_time = 0;   // committer time, unix seconds: what since/until compare
  std::string subject;       // first paragraph of the message on one line (git's %s)
  std::string path;          // the file's path at this commit (for deleted: the removed path)
  std::string blob_id;       // 40 hex digits; empty when kind == deleted
  bool symlink = false;      // the blob is a symbolic link's target, not the file's bytes
  std::string renamed_from;  // the path in the first parent when kind == renamed, else empty
  VersionKind kind = VersionKind::changed;
  // The versions this one follows in the history graph, first parent first: git's rewritten
  // parents (`git log --parents -- <path>`), each the commit_id of a version of the walk. A
  // parent outside the selection (-n, a range, a date limit) may be named all the same.
  std::vector<std::string> parents;
  // The commit_id of the version whose file this commit's first parent holds — what its step is
  // computed against, for a merge too; empty when there is none (the first version, a cut
  // history, a parent outside the range). When max_count stopped the walk before it, the id of
  // the first parent commit instead: the history goes on there.
  std::string base;
  bool merge = false;    // the commit has more than one parent
  bool shallow = false;  // a shallow commit: its parents are not in this clone, history is cut
};

// Which commits of the range are walked, as git log's history simplification does for a path.
enum class HistoryMode {
  // git log's default: a merge that is TREESAME to a parent (took that side's file) is not a
  // version and only that parent is followed; other merges are versions.
  simplified,
  first_parent,  // --first-parent: one straight chain of first parents
  // --full-history: every parent is followed; a merge is a version when its file differs from
  // any parent's.
  full,
};

struct WalkOptions {
  // Like git log's arguments: "A..B" (B without A), "A...B" (either but not both), "^A" (exclude
  // A), and any name git_revparse_single knows (HEAD, branches, tags, ids, "HEAD~2"). Empty means
  // HEAD. As in git, a list holding only exclusions ("^A") selects nothing.
  std::vector<std::string> revisions;
  // The file, relative to the top of the tree (repository_path's result). Precondition: non-empty.
  std::string path;
  // Which parents are followed and which merges are versions (see HistoryMode). Each parent line
  // is followed with its own path, so a rename on one branch does not redirect the others.
  HistoryMode history = HistoryMode::simplified;
  bool follow = true;  // follow renames (git log --follow); false stops where the path was added
  // Selection happens on the newest-first sequence, as in git: skip the `skip` newest versions,
  // then keep at most max_count (nullopt: all). So max_count = 3 keeps the three newest.
  std::optional<std::size_t> max_count;
  std::size_t skip = 0;
  // git date strings (see parse_date), empty for no limit; compared with the committer time,
  // both ends inclusive, as git log --since / --until.
  std::string since;
  std::string until;
  // The result is oldest first — the keyframe order, parents before children. reverse = true
  // gives newest first instead (what `git log --date-order` prints without --reverse).
  bool reverse = false;
};

// The versions of options.path in the range, oldest first (see WalkOptions::reverse): every
// commit where the file's blob or mode differs from the parent (TREESAME commits are skipped,
// merges as HistoryMode says), where the file is deleted (kind deleted; a later re-add has the
// deletion as its base), or where it was renamed (kind renamed, found by rename detection against the parent when the path is missing
// there; older commits are then searched under the old path).
// Throws FatalError (exit 128) for: a bad revision ("fatal: bad revision 'X'"), an unborn HEAD,
// a bad date, a path that is a directory, and a path that exists in no commit of a non-empty
// range ("fatal: path 'x/model.obj' does not exist in 'HEAD'; did you mean 'y/model.obj'?",
// suggesting files with the same base name at HEAD). A range with no commits gives no versions.
std::vector<Version> walk_history(const Repository& repo, const WalkOptions& options);

}  // namespace meshlog
