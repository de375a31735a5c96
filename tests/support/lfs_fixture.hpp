// Git LFS in tests, without depending on the machine: pointers and store objects written by code
// exactly as git-lfs writes them, a PATH on which git-lfs is hidden, and whether git-lfs is
// installed here (for the half of a test that needs the real one).
#pragma once

#include <string>

#include "support/git_repo.hpp"

namespace meshlog::test {

// The spec v1 pointer git-lfs commits for `content`: version, oid sha256:<hex>, size.
std::string lfs_pointer(const std::string& content);

// Writes `content` into a store's objects directory at git-lfs's layout
// (<objects_dir>/<oid[0:2]>/<oid[2:4]>/<oid>), creating directories; returns the file's path.
std::string store_lfs_object(const std::string& objects_dir, const std::string& content);

// Whether `git lfs version` runs with the machine's PATH.
bool git_lfs_installed();

// The environment entry "PATH=<the built binary's directory>:<links>", where <links> is a
// directory (made once per test run) of links to every program on the machine's PATH except
// git-lfs: git itself still runs, but `git lfs` is "not a git command". For git_meshlog's
// extra_env.
const std::string& env_without_git_lfs();

// What `git lfs install --local` leaves in a repository (the pre-push, post-checkout,
// post-commit and post-merge hooks, the lfs filter and lfs.repositoryformatversion in
// .git/config): the real command where git-lfs is installed, otherwise the same lines written
// by hand, so a repository "that ran git lfs install" exists on every machine.
void run_git_lfs_install(GitRepo& repo);

}  // namespace meshlog::test
