#include "support/git_repo.hpp"

#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "util/run_child.hpp"

namespace meshlog::test {

namespace fs = std::filesystem;

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

CommandResult run_command(const std::string& command_line) {
  ChildOptions shell;
  shell.argv = {"sh", "-c", command_line};
  shell.out = ChildOutput::capture;
  ChildResult child = run_child(shell);
  if (!child.started) throw std::runtime_error("cannot run sh for: " + command_line);
  return {child.exit_code, std::move(child.out)};
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    lines.push_back(line);
  }
  return lines;
}

static std::string make_temp_dir() {
  const char* base = getenv("TMPDIR");
  std::string pattern =
      std::string(base != nullptr && *base != 0 ? base : "/tmp") + "/meshlog-test-XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("mkdtemp failed for " + pattern);
  }
  // Canonical, so tests can compare it with paths libgit2 reports.
  return fs::canonical(pattern).string();
}

// The user's and the system's git configuration (hooks, signing, default branch, templates)
// must not leak into test histories.
static const char* kIsolatedGit =
    "GIT_CONFIG_NOSYSTEM=1 GIT_CONFIG_GLOBAL=/dev/null GIT_TERMINAL_PROMPT=0 ";

GitRepo::GitRepo(const std::string& clone_from, const std::string& clone_options)
    : dir_(make_temp_dir()) {
  std::string cmd = std::string(kIsolatedGit) + "git init -q -b main " + shell_quote(dir_);
  if (!clone_from.empty()) {
    // git clone wants to create the directory itself; mkdtemp only reserved the name.
    fs::remove(dir_);
    cmd = std::string(kIsolatedGit) + "git clone -q " + clone_options + " " +
          shell_quote(clone_from) + " " + shell_quote(dir_);
  }
  if (run_command(cmd + " 2>&1").status != 0) {
    throw std::runtime_error("git init/clone failed: " + cmd);
  }
  git("config user.name 'Test Author'");
  git("config user.email author@example.com");
  git("config commit.gpgsign false");
}

GitRepo::~GitRepo() {
  std::error_code ignored;
  fs::remove_all(dir_, ignored);
}

std::string GitRepo::env_prefix() const {
  std::string date = "@" + std::to_string(time_) + " +0000";
  return std::string(kIsolatedGit) + "GIT_AUTHOR_DATE=" + shell_quote(date) +
         " GIT_COMMITTER_DATE=" + shell_quote(date) + " ";
}

std::string GitRepo::git(const std::string& args) {
  std::string cmd = env_prefix() + "git -C " + shell_quote(dir_) + " " + args;
  CommandResult result = run_command(cmd);
  if (result.status != 0) {
    throw std::runtime_error("git failed (" + std::to_string(result.status) + "): " + cmd);
  }
  return result.output;
}

void GitRepo::write(const std::string& path, const std::string& content) {
  fs::path full = fs::path(dir_) / path;
  fs::create_directories(full.parent_path());
  std::ofstream(full, std::ios::binary) << content;
  git("add -- " + shell_quote(path));
}

void GitRepo::remove(const std::string& path) {
  git("rm -q -- " + shell_quote(path));
}

void GitRepo::move(const std::string& from, const std::string& to) {
  fs::create_directories((fs::path(dir_) / to).parent_path());
  git("mv -- " + shell_quote(from) + " " + shell_quote(to));
}

std::string GitRepo::commit(const std::string& message) {
  git("commit -q --allow-empty -m " + shell_quote(message));
  time_ += 3600;
  std::string id = git("rev-parse HEAD");
  while (!id.empty() && (id.back() == '\n' || id.back() == '\r')) {
    id.pop_back();
  }
  return id;
}

TempDir::TempDir() : dir_(make_temp_dir()) {}

TempDir::~TempDir() {
  std::error_code ignored;
  fs::remove_all(dir_, ignored);
}

bool in_keyframe_cache(const std::string& root, const fs::path& file) {
  const std::string relative = fs::relative(file, root).string();
  for (size_t at = relative.find("meshlog/cache/"); at != std::string::npos;
       at = relative.find("meshlog/cache/", at + 1)) {
    if (at > 0 && relative[at - 1] != '/') continue;
    const fs::path git_dir = fs::path(root) / relative.substr(0, at);
    if (fs::exists(git_dir / "HEAD") && fs::exists(git_dir / "objects")) return true;
  }
  return false;
}

std::vector<std::pair<std::string, uint64_t>> hash_tree(const std::string& root) {
  std::vector<std::pair<std::string, uint64_t>> hashes;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || in_keyframe_cache(root, entry.path())) {
      continue;
    }
    std::ifstream in(entry.path(), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    uint64_t h = 1469598103934665603ull;  // FNV-1a: any change of a byte changes the hash
    for (unsigned char c : bytes) {
      h = (h ^ c) * 1099511628211ull;
    }
    hashes.emplace_back(fs::relative(entry.path(), root).string(), h ^ bytes.size());
  }
  std::sort(hashes.begin(), hashes.end());
  return hashes;
}

}  // namespace meshlog::test
