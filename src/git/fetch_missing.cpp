// Based on: git's promisor-remote.c (fetch_objects, promisor_remote_get_direct), which runs
// `git fetch` with the missing ids on stdin whenever an object of a partial clone is wanted.
#include "git/fetch_missing.hpp"

#include <cstdlib>
#include <cstring>
#include <string_view>

#include "util/run_child.hpp"

namespace meshlog {

std::vector<std::string> missing_objects(const Repository& repo,
                                         const std::vector<std::string>& ids) {
  git_odb* raw = nullptr;
  check(git_repository_odb(&raw, repo.get()), "opening the object database");
  OdbHandle odb(raw);
  git_odb_refresh(odb.get());  // see packs that a fetch just wrote
  std::vector<std::string> missing;
  for (const std::string& id : ids) {
    git_oid oid;
    if (git_oid_fromstrn(&oid, id.data(), id.size()) < 0 || !git_odb_exists(odb.get(), &oid))
      missing.push_back(id);
  }
  return missing;
}

std::vector<std::string> promisor_remotes(const Repository& repo) {
  git_config* raw = nullptr;
  if (git_repository_config_snapshot(&raw, repo.get()) < 0) return {};
  ConfigHandle config(raw);
  std::vector<std::string> remotes;
  // Every entry, matched here: Debian's libgit2 1.5 leaks the match data of each entry that a
  // glob iterator's regular expression does not match (libgit2 PR 6382, in 1.6).
  git_config_iterator* it = nullptr;
  if (git_config_iterator_new(&it, config.get()) == 0) {
    git_config_entry* entry = nullptr;
    while (git_config_next(&entry, it) == 0) {
      int on = 0;
      std::string_view name = entry->name;  // remote.<name>.promisor, the name itself any text
      if (name.size() > 16 && name.starts_with("remote.") && name.ends_with(".promisor") &&
          git_config_parse_bool(&on, entry->value) == 0 && on)
        remotes.emplace_back(name.substr(7, name.size() - 7 - 9));
    }
    git_config_iterator_free(it);
  }
  git_buf buf = GIT_BUF_INIT;
  if (git_config_get_string_buf(&buf, config.get(), "extensions.partialclone") == 0) {
    std::string name(buf.ptr, buf.size);
    std::erase(remotes, name);
    remotes.push_back(name);  // git moves it to the end of the list
  }
  git_buf_dispose(&buf);
  return remotes;
}

std::vector<std::string> fetch_missing_objects(const Repository& repo,
                                               const std::vector<std::string>& ids,
                                               const FetchMissingOptions& options) {
  std::vector<std::string> missing = missing_objects(repo, ids);
  const char* no_lazy = std::getenv("GIT_NO_LAZY_FETCH");
  if (no_lazy != nullptr && std::strcmp(no_lazy, "0") != 0 && *no_lazy) return missing;
  for (const std::string& remote : promisor_remotes(repo)) {
    if (missing.empty()) break;
    std::string input;
    for (const std::string& id : missing) input += id + "\n";
    run_helper({options.git, "--git-dir=" + repo.git_dir, "-c", "fetch.negotiationAlgorithm=noop",
                "fetch", remote, "--no-tags", "--no-write-fetch-head", "--recurse-submodules=no",
                "--filter=blob:none", "--stdin"},
               options.timeout_ms, input);
    missing = missing_objects(repo, missing);
  }
  return missing;
}

}  // namespace meshlog
