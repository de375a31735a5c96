#include "git/bisect_good.hpp"

#include <cstdint>
#include <limits>
#include <memory>

#include "git/libgit2.hpp"

namespace meshlog {

std::string bisect_good(const Repository& repo) {
  git_reference_iterator* raw = nullptr;
  if (git_reference_iterator_glob_new(&raw, repo.get(), "refs/bisect/good-*") < 0) return {};
  std::unique_ptr<git_reference_iterator, Git2Free<git_reference_iterator_free>> it(raw);
  std::string best;
  int64_t best_time = std::numeric_limits<int64_t>::min();
  git_reference* ref = nullptr;
  while (git_reference_next(&ref, it.get()) == 0) {
    std::unique_ptr<git_reference, Git2Free<git_reference_free>> owned(ref);
    git_object* obj = nullptr;
    if (git_reference_peel(&obj, ref, GIT_OBJECT_COMMIT) < 0) continue;
    CommitHandle commit(reinterpret_cast<git_commit*>(obj));
    int64_t time = git_commit_time(commit.get());
    if (time > best_time) {
      best_time = time;
      best = git_reference_name(ref);
    }
  }
  return best;
}

}  // namespace meshlog
