#include "git/repository.hpp"

#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <system_error>
#include <vector>

#include "git/read_tree_file.hpp"

namespace meshlog {

namespace fs = std::filesystem;

namespace {

std::optional<std::string> env_value(const char* name) {
  const char* value = getenv(name);
  if (value == nullptr) {
    return std::nullopt;
  }
  return std::string(value);
}

std::string with_slash(std::string dir) {
  if (!dir.empty() && dir.back() != '/') {
    dir += '/';
  }
  return dir;
}

// Makes `dir` the repository's work tree, in memory only (update_gitlink = 0: nothing is
// written). libgit2 1.5's git_repository_set_workdir leaks the path it normalised (realpath, a
// slash) when the work tree already is that path, so that call, which would change nothing, is
// not made.
void set_work_tree(git_repository* repo, const fs::path& dir) {
  std::error_code ec;
  const fs::path real = fs::canonical(dir, ec);
  const char* current = git_repository_workdir(repo);
  if (!ec && current != nullptr && with_slash(real.string()) == current) return;
  check(git_repository_set_workdir(repo, dir.c_str(), 0), "setting the work tree");
}

// The directory as git would see it after `chdir`: absolute, symlinks resolved.
fs::path canonical_dir(const std::string& dir) {
  std::error_code error;
  fs::path path = dir.empty() ? fs::current_path(error) : fs::absolute(dir, error);
  if (!error) {
    path = fs::canonical(path, error);
  }
  if (error || !fs::is_directory(path)) {
    throw fatal("cannot change to '" + dir + "': No such file or directory");
  }
  return path;
}

bool has_config(git_repository* repo, const char* key) {
  git_config* raw = nullptr;
  check(git_repository_config_snapshot(&raw, repo), "reading repository configuration");
  ConfigHandle config(raw);
  git_config_entry* entry = nullptr;
  int rc = git_config_get_entry(&entry, config.get(), key);
  if (rc == GIT_ENOTFOUND) {
    return false;
  }
  check(rc, "reading repository configuration");
  git_config_entry_free(entry);
  return true;
}

bool owned_by_someone_else(const fs::path& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && st.st_uid != ::geteuid();
}

// libgit2 1.5 refuses a repository owned by another user, as git does, but says "not found"
// (and takes only exact safe.directory paths, not "*"). The repository git would find from
// `start` when it is owned by someone else: the nearest directory up to the ceilings whose .git
// (or which, as a git directory itself) another user owns.
std::optional<fs::path> foreign_repository(const fs::path& start, const GitEnvironment& env) {
  std::vector<fs::path> ceilings;
  if (env.ceiling_directories) {
    std::stringstream list(*env.ceiling_directories);
    for (std::string item; std::getline(list, item, ':');)
      if (!item.empty()) ceilings.push_back(fs::path(item).lexically_normal());
  }
  for (fs::path dir = start;; dir = dir.parent_path()) {
    if (dir != start && std::find(ceilings.begin(), ceilings.end(), dir) != ceilings.end())
      return std::nullopt;
    std::error_code ec;
    const fs::path dot_git = dir / ".git";
    const bool bare = fs::is_regular_file(dir / "HEAD", ec) && fs::is_directory(dir / "objects", ec);
    if (fs::exists(dot_git, ec) || bare) {
      if (owned_by_someone_else(dir) || (!bare && owned_by_someone_else(dot_git))) return dir;
      return std::nullopt;
    }
    if (dir == dir.parent_path()) return std::nullopt;
  }
}

FatalError dubious_ownership(const fs::path& dir) {
  return fatal("detected dubious ownership in repository at '" + dir.string() +
               "'\nTo add an exception for this directory, call:\n\n"
               "        git config --global --add safe.directory " + dir.string());
}

}  // namespace

GitEnvironment git_environment_from_process() {
  GitEnvironment env;
  env.git_dir = env_value("GIT_DIR");
  env.work_tree = env_value("GIT_WORK_TREE");
  env.ceiling_directories = env_value("GIT_CEILING_DIRECTORIES");
  std::optional<std::string> across = env_value("GIT_DISCOVERY_ACROSS_FILESYSTEM");
  env.discovery_across_filesystem =
      across && (*across == "1" || *across == "true" || *across == "yes" || *across == "on");
  return env;
}

Repository open_repository(const std::string& start_dir, const GitEnvironment& env) {
  Repository repo;
  fs::path base = canonical_dir(start_dir);
  git_repository* raw = nullptr;
  if (env.git_dir) {
    fs::path git_dir = (base / *env.git_dir).lexically_normal();
    int rc = git_repository_open_ext(&raw, git_dir.c_str(), GIT_REPOSITORY_OPEN_NO_SEARCH, nullptr);
    if (rc == GIT_ENOTFOUND) {
      if (owned_by_someone_else(git_dir) && fs::exists(git_dir / "HEAD"))
        throw dubious_ownership(git_dir);
      throw fatal("not a git repository: '" + *env.git_dir + "'");
    }
    check(rc, "opening the repository");
  } else {
    unsigned flags = env.discovery_across_filesystem ? GIT_REPOSITORY_OPEN_CROSS_FS : 0;
    const char* ceilings = env.ceiling_directories ? env.ceiling_directories->c_str() : nullptr;
    int rc = git_repository_open_ext(&raw, base.c_str(), flags, ceilings);
    if (rc == GIT_ENOTFOUND) {
      if (std::optional<fs::path> foreign = foreign_repository(base, env))
        throw dubious_ownership(*foreign);
      throw fatal("not a git repository (or any of the parent directories): .git");
    }
    check(rc, "opening the repository");
  }
  repo.handle.reset(raw);

  if (env.work_tree) {
    set_work_tree(repo.get(), (base / *env.work_tree).lexically_normal());
  } else if (env.git_dir && !has_config(repo.get(), "core.worktree") &&
             !git_repository_is_bare(repo.get())) {
    // git: with GIT_DIR but no work tree configured, the current directory is the top.
    set_work_tree(repo.get(), base);
  }
  repo.git_dir = with_slash(git_repository_path(repo.get()));
  const char* workdir = git_repository_workdir(repo.get());
  repo.workdir = workdir != nullptr ? with_slash(workdir) : "";
  return repo;
}

std::string repository_path(const Repository& repo, const std::string& start_dir,
                            const std::string& user_path) {
  auto outside = [&]() {
    return fatal(user_path + ": '" + user_path + "' is outside repository at '" +
                 (repo.workdir.empty() ? repo.git_dir : repo.workdir) + "'");
  };
  std::string_view rest = user_path;
  bool from_top = repo.workdir.empty();
  if (rest.substr(0, 2) == ":/") {
    rest.remove_prefix(2);
    from_top = true;
  }
  if (from_top) {
    std::optional<std::string> inside = normalize_tree_path(rest);
    if (!inside) {
      throw outside();
    }
    return *inside;
  }

  std::error_code error;
  fs::path top = fs::canonical(repo.workdir, error);
  if (error) {
    top = fs::path(repo.workdir).lexically_normal();
  }
  fs::path full = (canonical_dir(start_dir) / user_path).lexically_normal();
  if (full.has_filename() && full.has_parent_path()) {
    // Resolve symlinks in the directories but not in the file name itself: the file may not
    // exist in the work tree at all (deleted, or only in history).
    fs::path parent = fs::weakly_canonical(full.parent_path(), error);
    if (!error) {
      full = parent / full.filename();
    }
  } else {
    full = fs::weakly_canonical(full, error);
  }
  fs::path relative = full.lexically_relative(top);
  std::string text = relative.generic_string();
  if (relative.empty() || text == ".." || text.rfind("../", 0) == 0) {
    throw outside();
  }
  std::optional<std::string> inside = normalize_tree_path(text);
  if (!inside) {
    throw outside();
  }
  return *inside;
}

}  // namespace meshlog
