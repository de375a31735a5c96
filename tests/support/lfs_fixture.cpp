#include "support/lfs_fixture.hpp"

#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "util/sha256.hpp"

namespace meshlog::test {

namespace fs = std::filesystem;

std::string lfs_pointer(const std::string& content) {
  return "version https://git-lfs.github.com/spec/v1\noid sha256:" + sha256_hex(content) +
         "\nsize " + std::to_string(content.size()) + "\n";
}

std::string store_lfs_object(const std::string& objects_dir, const std::string& content) {
  std::string oid = sha256_hex(content);
  fs::path dir = fs::path(objects_dir) / oid.substr(0, 2) / oid.substr(2, 2);
  fs::create_directories(dir);
  std::string path = (dir / oid).string();
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

bool git_lfs_installed() {
  static const bool installed = run_command("git lfs version >/dev/null 2>&1").status == 0;
  return installed;
}

const std::string& env_without_git_lfs() {
  static TempDir links;  // removed when the test run ends
  static const std::string entry = [] {
    const char* machine_path = std::getenv("PATH");
    std::istringstream dirs(machine_path ? machine_path : "/usr/bin:/bin");
    std::set<std::string> seen = {"git-lfs"};
    for (std::string dir; std::getline(dirs, dir, ':');) {
      std::error_code ec;
      for (const auto& entry : fs::directory_iterator(dir, ec)) {
        std::string name = entry.path().filename().string();
        // The first of a name on PATH wins, as for the shell.
        if (!seen.insert(name).second) continue;
        fs::create_symlink(entry.path(), fs::path(links.dir()) / name, ec);
      }
    }
    return "PATH=" + fs::path(MESHLOG_BINARY).parent_path().string() + ":" + links.dir();
  }();
  return entry;
}

void run_git_lfs_install(GitRepo& repo) {
  if (git_lfs_installed()) {
    repo.git("lfs install --local >/dev/null");
    return;
  }
  // git-lfs 3's hooks and settings, byte for byte what reading must leave alone.
  for (const char* hook : {"pre-push", "post-checkout", "post-commit", "post-merge"}) {
    std::string path = repo.dir() + "/.git/hooks/" + hook;
    std::ofstream(path) << "#!/bin/sh\ncommand -v git-lfs >/dev/null 2>&1 || { echo >&2 "
                           "\"\\nThis repository is configured for Git LFS but 'git-lfs' was "
                           "not found on your path.\\n\"; exit 2; }\ngit lfs "
                        << hook << " \"$@\"\n";
    chmod(path.c_str(), 0755);
  }
  repo.git("config lfs.repositoryformatversion 0");
  repo.git("config filter.lfs.clean 'git-lfs clean -- %f'");
  repo.git("config filter.lfs.smudge 'git-lfs smudge -- %f'");
  repo.git("config filter.lfs.process 'git-lfs filter-process'");
  repo.git("config filter.lfs.required true");
}

}  // namespace meshlog::test
