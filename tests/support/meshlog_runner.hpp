// Running the built git-meshlog in end-to-end tests, and the small text checks they share.
#pragma once

#include <string>
#include <vector>

#include "support/git_repo.hpp"
#include "support/run_process.hpp"

namespace meshlog::test {

// The environment under which git finds the built git-meshlog first on PATH and ignores the
// machine's own git configuration (system and global), with `home` as HOME and no pager.
std::vector<std::string> git_env(const std::string& home);

// Runs `git <args>` in `cwd` under git_env(cwd) plus `extra_env` (NAME=VALUE entries that
// override it), and CHECKs that the run left every file under `cwd` (a repository: objects,
// refs, index, work tree) byte-identical: for git commands that call git-meshlog (textconv,
// external diff).
ProcessResult git_unchanged(const std::string& cwd, std::vector<std::string> args,
                            const std::vector<std::string>& extra_env = {});

// git_unchanged for `git meshlog <args>`.
ProcessResult git_meshlog(const std::string& cwd, std::vector<std::string> args,
                          const std::vector<std::string>& extra_env = {});

// Writes `bytes` to dir/name and returns the path.
std::string write_file(const TempDir& dir, const std::string& name, const std::string& bytes);

bool contains(const std::string& text, const std::string& part);
size_t count(const std::string& text, const std::string& part);  // occurrences, overlapping too

}  // namespace meshlog::test
