// Opening a repository the way git does, and turning a path typed by the user into a path inside
// the repository's tree (like a git pathspec). Opening never writes to the repository.
#pragma once

#include <optional>
#include <string>

#include "git/libgit2.hpp"

namespace meshlog {

// The environment variables git consults when it looks for a repository. Passed explicitly so
// the lookup is testable; git_environment_from_process() reads the real ones.
struct GitEnvironment {
  std::optional<std::string> git_dir;              // GIT_DIR: the repository, no discovery
  std::optional<std::string> work_tree;            // GIT_WORK_TREE: overrides the work tree
  std::optional<std::string> ceiling_directories;  // GIT_CEILING_DIRECTORIES, ':'-separated
  bool discovery_across_filesystem = false;        // GIT_DISCOVERY_ACROSS_FILESYSTEM
};
GitEnvironment git_environment_from_process();

struct Repository {
  Libgit2Session session;  // declared first: libgit2 stays initialised until handle is freed
  RepositoryHandle handle;
  std::string git_dir;  // absolute, with a trailing '/'
  std::string workdir;  // absolute, with a trailing '/'; empty for a bare repository

  git_repository* get() const { return handle.get(); }
};

// Opens the repository for start_dir (`-C <dir>`, or the current directory when empty).
// Relative GIT_DIR / GIT_WORK_TREE are taken relative to start_dir, as git does after `-C`.
// Without GIT_DIR, discovers from start_dir upward (a .git directory or file, or a bare
// repository). With GIT_DIR but neither GIT_WORK_TREE nor core.worktree, start_dir is the top
// of the work tree (git's rule).
// Throws FatalError "fatal: not a git repository (or any of the parent directories): .git", or
// git's "fatal: detected dubious ownership in repository at '<dir>'" with its safe.directory
// hint when the repository found is another user's and not trusted.
Repository open_repository(const std::string& start_dir, const GitEnvironment& env);

// Turns a path as typed on the command line, relative to start_dir (or absolute), into a path
// relative to the top of the work tree: "../b/model.obj" from "<top>/a" gives "b/model.obj".
// ":/x" means "x" from the top (git's pathspec magic); in a bare repository every path is from
// the top. Symlinked directories in start_dir and the work tree are resolved before comparing.
// Throws FatalError "fatal: <path>: '<path>' is outside repository at '<top>'" when the path
// leaves the work tree; "" for the top itself.
std::string repository_path(const Repository& repo, const std::string& start_dir,
                            const std::string& user_path);

}  // namespace meshlog
