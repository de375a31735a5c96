// Git LFS: recognising pointer files and asking the `git lfs` program for the real content.
// A model stored with LFS shows up in history as a ~130-byte text pointer; without git-lfs the
// caller keeps the frame and marks it `lfs-pointer`.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace meshlog {

// True when bytes are an LFS pointer: smaller than 1024 bytes (the spec's limit), starting with
// the line "version https://git-lfs.github.com/spec/v1" and carrying "oid " and "size " lines.
bool is_lfs_pointer(std::string_view bytes);

struct LfsOptions {
  std::string git = "git";  // the git program, looked up in PATH (tests pass a fake one)
  int timeout_ms = 120000;  // a smudge may download; past this the child is killed
  std::size_t max_bytes = std::size_t(1) << 31;  // larger content is refused, not truncated
};

// True when `<git> lfs version` runs and exits 0.
bool lfs_available(const LfsOptions& options = {});

// Runs `<git> -C <workdir> lfs smudge` with the pointer on stdin (no shell: arguments are passed
// as they are) and returns its stdout when it exits 0. nullopt when git-lfs is not installed,
// the smudge fails, times out or exceeds max_bytes. Prompts for credentials are disabled
// (GIT_TERMINAL_PROMPT=0) so it cannot wait for a user. workdir: the repository's work tree (or
// git directory when bare).
std::optional<std::string> lfs_smudge(const std::string& workdir, std::string_view pointer,
                                      const LfsOptions& options = {});

}  // namespace meshlog
