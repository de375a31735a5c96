// Based on: the paper's input, §3.2 "a collection of consecutive models is loaded" — here the
// keyframes are the versions of one file in git history; and git's own rules for which commits
// `git log --follow -- <path>` shows (revision.c TREESAME, tree-diff.c try_to_follow_renames).
#include "git/walk_history.hpp"

#include <time.h>

#include <algorithm>
#include <fstream>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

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

// The commits the revisions name: those to walk from, and those whose history is left out.
struct Tips {
  std::vector<git_oid> pushed;
  std::vector<git_oid> hidden;
};

// The commits the revisions name, with the meaning git log gives them.
Tips resolve_revisions(const Repository& repo, const std::vector<std::string>& revisions) {
  Tips tips;
  if (revisions.empty()) {
    if (git_repository_head_unborn(repo.get()) == 1) {
      throw_unborn(repo);
    }
    tips.pushed.push_back(resolve_single(repo, "HEAD", "HEAD"));
    return tips;
  }
  for (const std::string& revision : revisions) {
    if (revision.size() > 1 && revision[0] == '^') {
      tips.hidden.push_back(resolve_single(repo, revision.substr(1), revision));
      continue;
    }
    if (revision == "HEAD" && git_repository_head_unborn(repo.get()) == 1) {
      throw_unborn(repo);
    }
    git_revspec spec = {};
    const int rc = revision.empty() ? -1 : git_revparse(&spec, repo.get(), revision.c_str());
    // Owned before rc is looked at: for A..B with a bad B, libgit2 has already resolved A.
    ObjectHandle from(spec.from);
    ObjectHandle to(spec.to);
    if (rc < 0) throw fatal("bad revision '" + revision + "'");
    if (spec.flags & GIT_REVSPEC_SINGLE) {
      tips.pushed.push_back(commit_of(from.get(), revision));
    } else if (spec.flags & GIT_REVSPEC_MERGE_BASE) {
      // A...B: reachable from either side but not from both, i.e. hide every merge base.
      git_oid a = commit_of(from.get(), revision);
      git_oid b = commit_of(to.get(), revision);
      tips.pushed.push_back(a);
      tips.pushed.push_back(b);
      git_oidarray bases = {};
      int rc = git_merge_bases(&bases, repo.get(), &a, &b);
      if (rc != GIT_ENOTFOUND) {  // unrelated histories have no base: nothing to hide
        check(rc, "finding merge bases");
        tips.hidden.insert(tips.hidden.end(), bases.ids, bases.ids + bases.count);
        git_oidarray_dispose(&bases);
      }
    } else {
      // A..B: B without A.
      tips.hidden.push_back(commit_of(from.get(), revision));
      tips.pushed.push_back(commit_of(to.get(), revision));
    }
  }
  return tips;
}

// The shallow commits of a shallow clone (the commondir's `shallow` file, one id a line): their
// parents are not in the repository, so the walk treats them as roots, as git does.
std::unordered_set<std::string> shallow_commits(const Repository& repo) {
  std::unordered_set<std::string> out;
  if (git_repository_is_shallow(repo.get()) != 1) {
    return out;
  }
  std::ifstream file(std::string(git_repository_commondir(repo.get())) + "shallow");
  git_oid id;
  for (std::string line; std::getline(file, line);) {
    if (line.size() >= GIT_OID_HEXSZ && git_oid_fromstrn(&id, line.data(), GIT_OID_HEXSZ) == 0) {
      out.insert(oid_key(&id));
    }
  }
  return out;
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
  int rc = git_diff_find_similar(diff.get(), &find);
  if (rc == GIT_ENOTFOUND) {
    // A partial clone lacks the blobs that similarity needs: renames with the same blob are
    // still found, from the ids alone.
    find.flags |= GIT_DIFF_FIND_EXACT_MATCH_ONLY;
    rc = git_diff_find_similar(diff.get(), &find);
  }
  check(rc, "detecting renames");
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

namespace {

// One commit of the range as the walk sees it.
struct Node {
  CommitHandle commit;
  int64_t time = 0;
  bool shallow = false;  // listed in .git/shallow: walked as a root
  // The parents the walk looks at (all, or the first with --first-parent; none when shallow),
  // and for each the index of its Node, or -1 when it is outside the range (hidden).
  std::vector<git_oid> parents;
  std::vector<int64_t> node_of;
  unsigned pending_children = 0;  // children in the range not visited yet
  bool reached = false;           // a tip, or a parent that a reached child follows
  bool visited = false;
  std::optional<std::string> path;  // the path to look for, set by the first child that follows
  // Set when visited:
  bool shown = false;          // a version (before date limits)
  std::vector<size_t> followed;  // indices into parents
  int64_t same_parent = -1;    // the first parent (index) whose file equals this commit's
  int64_t version = -1;        // index in newest_first when listed
};

}  // namespace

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
  const bool first_parent = options.history == HistoryMode::first_parent;
  Tips tips = resolve_revisions(repo, options.revisions);
  // libgit2's revwalk cannot stop at a shallow boundary (it loads the missing parents), and
  // git's simplification follows only some parents of a merge: the walk is done here.
  std::unordered_set<std::string> shallow = shallow_commits(repo);

  // Everything reachable from a hidden commit is out of the range (A..B, ^A, A...B).
  std::unordered_set<std::string> hidden, bottoms;
  for (const git_oid& id : tips.hidden) {
    bottoms.insert(oid_key(&id));
  }
  for (std::vector<git_oid> todo = tips.hidden; !todo.empty();) {
    git_oid id = todo.back();
    todo.pop_back();
    if (!hidden.insert(oid_key(&id)).second || shallow.count(oid_key(&id))) {
      continue;
    }
    CommitHandle commit = lookup_commit(repo, &id);
    for (unsigned i = 0; i < git_commit_parentcount(commit.get()); ++i) {
      todo.push_back(*git_commit_parent_id(commit.get(), i));
    }
  }

  // The commits of the range, each with the parents the walk looks at.
  std::vector<Node> nodes;
  std::unordered_map<std::string, std::size_t> node_index;
  auto add_node = [&](const git_oid& id) -> int64_t {
    std::string key = oid_key(&id);
    if (hidden.count(key)) {
      return -1;
    }
    auto [it, fresh] = node_index.try_emplace(key, nodes.size());
    if (fresh) {
      Node node;
      node.commit = lookup_commit(repo, &id);
      node.time = git_commit_time(node.commit.get());
      node.shallow = shallow.count(key) > 0;
      nodes.push_back(std::move(node));
    }
    return int64_t(it->second);
  };
  for (const git_oid& id : tips.pushed) {
    if (int64_t tip = add_node(id); tip >= 0) {
      nodes[std::size_t(tip)].reached = true;
    }
  }
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (nodes[n].shallow) {
      continue;
    }
    unsigned count = git_commit_parentcount(nodes[n].commit.get());
    for (unsigned i = 0; i < (first_parent ? std::min(count, 1u) : count); ++i) {
      git_oid parent_id = *git_commit_parent_id(nodes[n].commit.get(), i);
      int64_t parent = add_node(parent_id);
      nodes[n].parents.push_back(parent_id);
      nodes[n].node_of.push_back(parent);
      if (parent >= 0) {
        ++nodes[std::size_t(parent)].pending_children;
      }
    }
  }

  // Children before parents, newest committer date first among the ready ones (git log
  // --date-order), so a commit's path is known from its children's renames before it is
  // visited; ties in the order the commits were found.
  using Ready = std::tuple<int64_t, int64_t, std::size_t>;  // time, -arrival, node
  std::priority_queue<Ready> ready;
  int64_t arrivals = 0;
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (nodes[n].pending_children == 0) {
      ready.emplace(nodes[n].time, -arrivals++, n);
    }
  }
  std::vector<std::size_t> visit_order;
  std::vector<Version> newest_first;
  bool walked_any = false;
  bool seen_file = false;
  bool seen_directory = false;
  bool seen_submodule = false;
  while (!ready.empty() && (!wanted || newest_first.size() < *wanted)) {
    std::size_t n = std::get<2>(ready.top());
    ready.pop();
    Node& node = nodes[n];
    node.visited = true;
    visit_order.push_back(n);
    for (int64_t parent : node.node_of) {
      if (parent >= 0 && --nodes[std::size_t(parent)].pending_children == 0) {
        ready.emplace(nodes[std::size_t(parent)].time, -arrivals++, std::size_t(parent));
      }
    }
    if (!node.reached) {
      continue;  // only reachable through parents that simplification dropped
    }
    walked_any = true;
    std::string path = node.path.value_or(*start_path);
    TreeHandle tree = tree_of(node.commit.get());
    Entry here = entry_at(tree.get(), path);
    seen_file |= here.file;
    seen_directory |= here.directory;
    seen_submodule |= here.submodule;

    std::vector<std::string> parent_paths(node.parents.size(), path);
    std::string first_parent_source;  // renamed_from against the first parent
    bool any_relevant = false, relevant_change = false, irrelevant_change = false;
    int64_t relevant_same = -1;
    for (std::size_t i = 0; i < node.parents.size(); ++i) {
      CommitHandle parent = lookup_commit(repo, &node.parents[i]);
      TreeHandle parent_tree = tree_of(parent.get());
      Entry there = entry_at(parent_tree.get(), path);
      std::string source;
      if (here.file && !there.file && options.follow) {
        if (auto old_path = renamed_from(repo, parent_tree.get(), tree.get(), path)) {
          source = *old_path;
          parent_paths[i] = *old_path;
          there = entry_at(parent_tree.get(), parent_paths[i]);
        }
      }
      seen_file |= there.file;
      bool same = source.empty() && same_file(here, there);
      // git's relevant parents: those in the range and the bottoms of the range (A in A..B);
      // when there are any, only they decide whether the commit changed the file.
      bool relevant = node.node_of[i] >= 0 || bottoms.count(oid_key(&node.parents[i]));
      any_relevant |= relevant;
      (relevant ? relevant_change : irrelevant_change) |= !same;
      if (same && node.same_parent < 0) {
        node.same_parent = int64_t(i);
      }
      if (same && relevant && relevant_same < 0) {
        relevant_same = int64_t(i);
      }
      if (i == 0) {
        first_parent_source = source;
      }
    }
    if (node.parents.empty()) {
      node.shown = here.file;
    } else if (options.history == HistoryMode::simplified && node.parents.size() > 1 &&
               relevant_same >= 0) {
      // The merge took this parent's file: the other sides' changes did not reach it.
      node.followed = {std::size_t(relevant_same)};
      node.same_parent = relevant_same;
    } else {
      for (std::size_t i = 0; i < node.parents.size(); ++i) {
        node.followed.push_back(i);
      }
      node.shown = any_relevant ? relevant_change : irrelevant_change;
    }
    for (std::size_t i : node.followed) {
      if (int64_t parent = node.node_of[i]; parent >= 0) {
        Node& followed = nodes[std::size_t(parent)];
        followed.reached = true;
        if (!followed.path) {
          followed.path = parent_paths[i];
        }
      }
    }
    if (!node.shown) {
      continue;
    }
    Version version = describe(node.commit.get());
    if ((since && version.commit_time < *since) || (until && version.commit_time > *until)) {
      continue;
    }
    version.path = path;
    version.merge = git_commit_parentcount(node.commit.get()) > 1;
    version.shallow = node.shallow;
    if (here.file) {
      version.blob_id = oid_hex(&here.id);
      version.symlink = here.mode == GIT_FILEMODE_LINK;
      version.kind = first_parent_source.empty() ? VersionKind::changed : VersionKind::renamed;
      version.renamed_from = first_parent_source;
    } else {
      version.kind = VersionKind::deleted;
    }
    node.version = int64_t(newest_first.size());
    newest_first.push_back(std::move(version));
  }

  // Parent rewriting, parents first: a commit that is not a version stands for the versions it
  // leads to (its followed parents'), and holds the file of the parent it is TREESAME to.
  std::vector<std::vector<std::size_t>> shown_at(nodes.size());
  std::vector<int64_t> base_of(nodes.size(), -1);
  auto rewritten = [&](const Node& node, std::size_t i) -> const std::vector<std::size_t>* {
    int64_t parent = node.node_of[i];
    return parent >= 0 && nodes[std::size_t(parent)].visited ? &shown_at[std::size_t(parent)]
                                                             : nullptr;
  };
  for (auto it = visit_order.rbegin(); it != visit_order.rend(); ++it) {
    const Node& node = nodes[*it];
    if (!node.reached) {
      continue;
    }
    std::vector<std::size_t> parents;
    for (std::size_t i : node.followed) {
      if (const std::vector<std::size_t>* shown_parents = rewritten(node, i)) {
        for (std::size_t p : *shown_parents) {
          if (std::find(parents.begin(), parents.end(), p) == parents.end()) {
            parents.push_back(p);
          }
        }
      }
    }
    int64_t base = -1;  // the version the first parent holds (for a version), or the same parent's
    std::size_t from = node.shown ? 0 : std::size_t(std::max<int64_t>(node.same_parent, 0));
    if (!node.parents.empty() && (node.shown || node.same_parent >= 0) &&
        node.node_of[from] >= 0) {
      // A parent the walk stopped before (max_count) stands for the versions behind it.
      std::size_t parent = std::size_t(node.node_of[from]);
      base = nodes[parent].visited ? base_of[parent] : int64_t(parent);
    }
    if (!node.shown) {
      shown_at[*it] = std::move(parents);
      base_of[*it] = base;
      continue;
    }
    shown_at[*it] = {*it};
    base_of[*it] = int64_t(*it);
    if (node.version >= 0) {
      Version& version = newest_first[std::size_t(node.version)];
      for (std::size_t p : parents) {
        version.parents.push_back(oid_hex(git_commit_id(nodes[p].commit.get())));
      }
      if (base >= 0) {
        version.base = oid_hex(git_commit_id(nodes[std::size_t(base)].commit.get()));
      }
    }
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
