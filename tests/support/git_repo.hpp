// GitRepo: a throwaway git repository made with the real git binary, for tests that need a
// history. The directory lives under $TMPDIR (or /tmp) and is removed in the destructor.
// Commits get fixed, increasing author and committer dates (one hour apart from
// 2024-01-01T00:00:00Z) so hashes and dates are the same on every run. Global and system git
// configuration are ignored so the machine's settings cannot change the history.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace meshlog::test {

// Quotes one argument for /bin/sh: 'it'\''s' style.
std::string shell_quote(const std::string& text);

// Runs a shell command line; returns its stdout (stderr is left alone) and its exit status.
struct CommandResult {
  int status = 0;
  std::string output;
};
CommandResult run_command(const std::string& command_line);

// Splits text into lines, dropping the trailing empty line.
std::vector<std::string> split_lines(const std::string& text);

class GitRepo {
 public:
  // Creates an empty repository with branch `main` (or, with clone_from, a clone of that
  // repository, URL or bundle, made with `git clone -q <clone_options>`: "--depth 3",
  // "--filter=blob:none").
  explicit GitRepo(const std::string& clone_from = "", const std::string& clone_options = "");
  ~GitRepo();
  GitRepo(const GitRepo&) = delete;
  GitRepo& operator=(const GitRepo&) = delete;

  const std::string& dir() const { return dir_; }

  // Runs `git <args>` inside the repository (args is a shell fragment: quote paths with
  // shell_quote) with the fixed dates of the next commit; returns stdout, throws
  // std::runtime_error when git fails.
  std::string git(const std::string& args);

  // Writes a file (creating directories) relative to the work tree, and `git add`s it.
  void write(const std::string& path, const std::string& content);
  void remove(const std::string& path);                       // git rm -q
  void move(const std::string& from, const std::string& to);  // git mv
  // Commits everything staged (allowing empty commits); returns the full commit id.
  std::string commit(const std::string& message);

  // Unix time the next commit will get (each commit advances it by one hour).
  int64_t next_time() const { return time_; }

 private:
  std::string env_prefix() const;
  std::string dir_;
  int64_t time_ = 1704067200;  // 2024-01-01T00:00:00Z
};

// A temporary directory removed in the destructor (for "not a repository" cases).
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
};

// Whether `file` is in the keyframe cache of a git directory under `root`
// (<git dir>/meshlog/cache/), the one place git-meshlog may write in a repository.
bool in_keyframe_cache(const std::string& root, const std::filesystem::path& file);

// Content hash of every file under root (the .git directory included, its keyframe cache not),
// keyed by relative path, to prove that reading a repository changed nothing else.
std::vector<std::pair<std::string, uint64_t>> hash_tree(const std::string& root);

}  // namespace meshlog::test
