// Based on: the paper's input, §3.2 "a collection of consecutive models is loaded" — here the
// keyframes are the versions of one file in git history; and git's own rules for which commits
// `git log --follow -- <path>` shows (revision.c TREESAME, tree-diff.c try_to_follow_renames).
#include "git/walk_history.hpp"

#include <time.h>

#include <algorithm>
#include <unordered_map>

#include "git/parse_date.hpp"
#include "git/read_tree_file.hpp"

namespace meshlog {

namespace {

using ReferenceHandle = std::unique_ptr<git_reference, Git2Free<git_reference_free>>;

std::string oid_hex(const git_oid* oid) {
  char hex[GIT_OID_HEXSZ + 1];
  git_oid_tostr(hex, sizeof hex, oid);
  return hex;
}

std::string oid_key(const git_oid* oid) {
  return std::string(reinterpret_cast<const char*>(oid->id), GIT_OID_RAWSZ);
}

std::string quoted_revisions(const std::vector<std::string>& revisions) {
  if (revisions.empty()) {
    return "HEAD";
  }
  std::string out;
  for (const std::string& revision : revisions) {
    out += (out.empty() ? "" : " ") + revision;
  }
  return out;
}

// Peels a parsed revision to its commit; a revision naming a tree or blob is a bad revision.
git_oid commit_of(git_object* object, const std::string& revision) {
  git_object* raw = nullptr;
  if (git_object_peel(&raw, object, GIT_OBJECT_COMMIT) < 0) {
    throw fatal("bad revision '" + revision + "'");
  }
  ObjectHandle commit(raw);
  return *git_object_id(commit.get());
}

git_oid resolve_single(const Repository& repo, const std::string& name,
                       const std::string& revision) {
  git_object* raw = nullptr;
  if (git_revparse_single(&raw, repo.get(), name.c_str()) < 0) {
    throw fatal("bad revision '" + revision + "'");
  }
  ObjectHandle object(raw);
  return commit_of(object.get(), revision);
}

// An unborn HEAD is not a bad revision but an empty branch; say it the way git does.
[[noreturn]] void throw_unborn(const Repository& repo) {
  std::string branch = "HEAD";
  git_reference* raw = nullptr;
  if (git_reference_lookup(&raw, repo.get(), "HEAD") == 0) {
    ReferenceHandle head(raw);
    if (const char* target = git_reference_symbolic_target(head.get())) {
      branch = target;
      if (branch.rfind("refs/heads/", 0) == 0) {
        branch = branch.substr(11);
      }
    }
  }
  throw fatal("your current branch '" + branch + "' does not have any commits yet");
}

// Pushes and hides the commits the revisions name, with the meaning git log gives them.
void add_revisions(const Repository& repo, git_revwalk* walk,
                   const std::vector<std::string>& revisions) {
  if (revisions.empty()) {
    if (git_repository_head_unborn(repo.get()) == 1) {
      throw_unborn(repo);
    }
    check(git_revwalk_push_head(walk), "walking from HEAD");
    return;
  }
  for (const std::string& revision : revisions) {
    if (revision.size() > 1 && revision[0] == '^') {
      git_oid hidden = resolve_single(repo, revision.substr(1), revision);
      check(git_revwalk_hide(walk, &hidden), "excluding a revision");
      continue;
    }
    if (revision == "HEAD" && git_repository_head_unborn(repo.get()) == 1) {
      throw_unborn(repo);
    }
    git_revspec spec = {};
    if (revision.empty() || git_revparse(&spec, repo.get(), revision.c_str()) < 0) {
      throw fatal("bad revision '" + revision + "'");
    }
    ObjectHandle from(spec.from);
    ObjectHandle to(spec.to);
    if (spec.flags & GIT_REVSPEC_SINGLE) {
      git_oid id = commit_of(from.get(), revision);
      check(git_revwalk_push(walk, &id), "adding a revision");
    } else if (spec.flags & GIT_REVSPEC_MERGE_BASE) {
      // A...B: reachable from either side but not from both, i.e. hide every merge base.
      git_oid a = commit_of(from.get(), revision);
      git_oid b = commit_of(to.get(), revision);
      check(git_revwalk_push(walk, &a), "adding a revision");
      check(git_revwalk_push(walk, &b), "adding a revision");
      git_oidarray bases = {};
      int rc = git_merge_bases(&bases, repo.get(), &a, &b);
      if (rc != GIT_ENOTFOUND) {  // unrelated histories have no base: nothing to hide
        check(rc, "finding merge bases");
        for (std::size_t i = 0; i < bases.count; ++i) {
          int hidden = git_revwalk_hide(walk, &bases.ids[i]);
          if (hidden < 0) {
            git_oidarray_dispose(&bases);
            check(hidden, "excluding a merge base");
          }
        }
        git_oidarray_dispose(&bases);
      }
    } else {
      // A..B: B without A.
      git_oid a = commit_of(from.get(), revision);
      git_oid b = commit_of(to.get(), revision);
      check(git_revwalk_hide(walk, &a), "excluding a revision");
      check(git_revwalk_push(walk, &b), "adding a revision");
    }
  }
}

// What a tree holds at one path: a file (blob, symlink), a directory, or nothing.
struct Entry {
  bool file = false;
  bool directory = false;
  bool submodule = false;  // a gitlink: a commit of another repository
  git_oid id = {};
  git_filemode_t mode = GIT_FILEMODE_UNREADABLE;
};

Entry entry_at(git_tree* tree, const std::string& path) {
  Entry result;
  git_tree_entry* raw = nullptr;
  int rc = git_tree_entry_bypath(&raw, tree, path.c_str());
  if (rc == GIT_ENOTFOUND) {
    return result;
  }
  check(rc, "looking up the path in a tree");
  TreeEntryHandle entry(raw);
  git_object_t type = git_tree_entry_type(entry.get());
  result.file = type == GIT_OBJECT_BLOB;
  result.directory = type == GIT_OBJECT_TREE;
  result.submodule = type == GIT_OBJECT_COMMIT;
  result.id = *git_tree_entry_id(entry.get());
  result.mode = git_tree_entry_filemode(entry.get());
  return result;
}

bool same_file(const Entry& a, const Entry& b) {
  if (a.file != b.file) {
    return false;
  }
  return !a.file || (git_oid_equal(&a.id, &b.id) && a.mode == b.mode);
}

// The path `path` in `tree` had in `parent_tree`, when rename detection says the file was moved
// there in this commit; nullopt when it was added (or not renamed). Like git's --follow, only
// renames count (not copies), with the default 50% similarity.
std::optional<std::string> renamed_from(const Repository& repo, git_tree* parent_tree,
                                        git_tree* tree, const std::string& path) {
  git_diff* raw = nullptr;
  check(git_diff_tree_to_tree(&raw, repo.get(), parent_tree, tree, nullptr), "diffing trees");
  DiffHandle diff(raw);
  git_diff_find_options find = GIT_DIFF_FIND_OPTIONS_INIT;
  find.flags = GIT_DIFF_FIND_RENAMES;
  check(git_diff_find_similar(diff.get(), &find), "detecting renames");
  std::size_t count = git_diff_num_deltas(diff.get());
  for (std::size_t i = 0; i < count; ++i) {
    const git_diff_delta* delta = git_diff_get_delta(diff.get(), i);
    if (delta->status == GIT_DELTA_RENAMED && delta->new_file.path != nullptr &&
        delta->old_file.path != nullptr && path == delta->new_file.path) {
      return std::string(delta->old_file.path);
    }
  }
  return std::nullopt;
}

TreeHandle tree_of(git_commit* commit) {
  git_tree* raw = nullptr;
  check(git_commit_tree(&raw, commit), "reading a commit tree");
  return TreeHandle(raw);
}

CommitHandle lookup_commit(const Repository& repo, const git_oid* id) {
  git_commit* raw = nullptr;
  check(git_commit_lookup(&raw, repo.get(), id), "reading a commit");
  return CommitHandle(raw);
}

Version describe(git_commit* commit) {
  Version version;
  version.commit_id = oid_hex(git_commit_id(commit));
  git_buf short_id = GIT_BUF_INIT;
  check(git_object_short_id(&short_id, reinterpret_cast<git_object*>(commit)),
        "abbreviating a commit id");
  version.short_id.assign(short_id.ptr, short_id.size);
  git_buf_dispose(&short_id);
  if (const git_signature* author = git_commit_author(commit)) {
    version.author_name = author->name != nullptr ? author->name : "";
    version.author_email = author->email != nullptr ? author->email : "";
    version.author_time = author->when.time;
    version.author_offset = author->when.offset;
  }
  version.commit_time = git_commit_time(commit);
  const char* subject = git_commit_summary(commit);
  version.subject = subject != nullptr ? subject : "";
  return version;
}

struct Suggestions {
  std::string base_name;
  std::vector<std::string> paths;
};

// Files at HEAD with the same base name as the missing path, for "did you mean".
std::vector<std::string> same_name_at_head(const Repository& repo, const std::string& path) {
  Suggestions found;
  found.base_name =
      path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  git_object* raw = nullptr;
  if (git_revparse_single(&raw, repo.get(), "HEAD^{tree}") < 0) {
    return {};  // unborn or broken HEAD: nothing to suggest
  }
  ObjectHandle tree(raw);
  auto visit = [](const char* root, const git_tree_entry* entry, void* payload) -> int {
    auto* found = static_cast<Suggestions*>(payload);
    if (git_tree_entry_type(entry) == GIT_OBJECT_BLOB &&
        found->base_name == git_tree_entry_name(entry)) {
      found->paths.push_back(std::string(root) + git_tree_entry_name(entry));
    }
    return found->paths.size() < 4 ? 0 : -1;  // enough to suggest: stop early in huge trees
  };
  git_tree_walk(reinterpret_cast<git_tree*>(tree.get()), GIT_TREEWALK_PRE, visit, &found);
  return found.paths;
}

[[noreturn]] void throw_missing(const Repository& repo, const WalkOptions& options) {
  std::string message =
      "path '" + options.path + "' does not exist in '" + quoted_revisions(options.revisions) + "'";
  std::vector<std::string> suggestions = same_name_at_head(repo, options.path);
  if (!suggestions.empty()) {
    message += "; did you mean ";
    for (std::size_t i = 0; i < suggestions.size(); ++i) {
      if (i > 0) {
        message += i + 1 == suggestions.size() ? " or " : ", ";
      }
      message += "'" + suggestions[i] + "'";
    }
    message += "?";
  }
  throw fatal(message);
}

std::optional<int64_t> date_limit(const std::string& text, const char* option) {
  if (text.empty()) {
    return std::nullopt;
  }
  std::optional<int64_t> seconds = parse_date(text, static_cast<int64_t>(time(nullptr)));
  if (!seconds) {
    throw fatal(std::string("invalid date for ") + option + ": '" + text + "'");
  }
  return seconds;
}

}  // namespace

const char* to_string(VersionKind kind) {
  switch (kind) {
    case VersionKind::changed:
      return "changed";
    case VersionKind::deleted:
      return "deleted";
    case VersionKind::renamed:
      return "renamed";
  }
  return "changed";
}

std::vector<Version> walk_history(const Repository& repo, const WalkOptions& options) {
  std::optional<std::string> start_path = normalize_tree_path(options.path);
  if (!start_path || start_path->empty()) {
    throw usage_error("a file path inside the repository is required, got '" + options.path + "'");
  }
  std::optional<int64_t> since = date_limit(options.since, "--since");
  std::optional<int64_t> until = date_limit(options.until, "--until");
  std::optional<std::size_t> wanted;  // versions to collect before the walk can stop
  if (options.max_count) {
    wanted = options.skip + *options.max_count;
  }

  git_revwalk* raw_walk = nullptr;
  check(git_revwalk_new(&raw_walk, repo.get()), "starting the history walk");
  RevwalkHandle walk(raw_walk);
  // Children before parents, so a commit's path is known (from its child's renames) before it
  // is visited; ties by time give git log's familiar order.
  check(git_revwalk_sorting(walk.get(), GIT_SORT_TOPOLOGICAL | GIT_SORT_TIME),
        "sorting the history walk");
  if (options.first_parent) {
    check(git_revwalk_simplify_first_parent(walk.get()), "restricting to first parents");
  }
  add_revisions(repo, walk.get(), options.revisions);

  // The path to look for in commits not visited yet, set by their children: it differs from the
  // start path once a rename was followed.
  std::unordered_map<std::string, std::string> path_for;
  std::vector<Version> newest_first;
  bool walked_any = false;
  bool seen_file = false;
  bool seen_directory = false;
  bool seen_submodule = false;
  git_oid id;
  while (!wanted || newest_first.size() < *wanted) {
    int rc = git_revwalk_next(&id, walk.get());
    if (rc == GIT_ITEROVER) {
      break;
    }
    check(rc, "walking the history");
    walked_any = true;
    CommitHandle commit = lookup_commit(repo, &id);
    std::string path = *start_path;
    if (auto found = path_for.find(oid_key(&id)); found != path_for.end()) {
      path = std::move(found->second);
      path_for.erase(found);
    }
    TreeHandle tree = tree_of(commit.get());
    Entry here = entry_at(tree.get(), path);
    seen_file |= here.file;
    seen_directory |= here.directory;
    seen_submodule |= here.submodule;

    unsigned parents = git_commit_parentcount(commit.get());
    unsigned walked_parents = options.first_parent ? std::min(parents, 1u) : parents;
    bool same_as_a_parent = false;
    std::string first_parent_source;  // renamed_from against the first parent
    Entry first_parent_entry;
    for (unsigned i = 0; i < walked_parents; ++i) {
      const git_oid* parent_id = git_commit_parent_id(commit.get(), i);
      CommitHandle parent = lookup_commit(repo, parent_id);
      TreeHandle parent_tree = tree_of(parent.get());
      std::string parent_path = path;
      Entry there = entry_at(parent_tree.get(), path);
      std::string source;
      if (here.file && !there.file && options.follow) {
        if (auto old_path = renamed_from(repo, parent_tree.get(), tree.get(), path)) {
          source = *old_path;
          parent_path = *old_path;
          there = entry_at(parent_tree.get(), parent_path);
        }
      }
      seen_file |= there.file;
      same_as_a_parent |= source.empty() && same_file(here, there);
      if (i == 0) {
        first_parent_source = source;
        first_parent_entry = there;
      }
      path_for.try_emplace(oid_key(parent_id), parent_path);
    }
    bool is_version = walked_parents == 0 ? here.file : !same_as_a_parent;
    if (!is_version) {
      continue;
    }
    Version version = describe(commit.get());
    if ((since && version.commit_time < *since) || (until && version.commit_time > *until)) {
      continue;
    }
    version.path = path;
    if (here.file) {
      version.blob_id = oid_hex(&here.id);
      version.symlink = here.mode == GIT_FILEMODE_LINK;
      version.kind = first_parent_source.empty() ? VersionKind::changed : VersionKind::renamed;
      version.renamed_from = first_parent_source;
    } else {
      version.kind = VersionKind::deleted;
    }
    newest_first.push_back(std::move(version));
  }

  if (newest_first.empty() && walked_any && !seen_file) {
    if (seen_directory) {
      throw fatal("path '" + *start_path + "' is a directory; give the path of one model file");
    }
    if (seen_submodule) {
      throw fatal("path '" + *start_path +
                  "' is a submodule; run git meshlog inside it, on a model file there");
    }
    throw_missing(repo, options);
  }
  std::vector<Version> selected;
  for (std::size_t i = options.skip; i < newest_first.size(); ++i) {
    if (options.max_count && selected.size() >= *options.max_count) {
      break;
    }
    selected.push_back(std::move(newest_first[i]));
  }
  if (!options.reverse) {
    std::reverse(selected.begin(), selected.end());
  }
  return selected;
}

}  // namespace meshlog
