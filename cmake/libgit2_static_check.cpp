// Links as git-meshlog links libgit2 from its static archives (CMakeLists.txt): with
// git/libgit2_stand_ins in place of libgit2's TLS, SSH and Negotiate code, and without the
// libraries those need. It only has to link; it is never run.
#include <git2.h>

int main() {
  git_libgit2_init();
  git_repository* repo = nullptr;
  git_repository_open_ext(&repo, ".", 0, nullptr);
  git_remote* remote = nullptr;
  git_remote_create_anonymous(&remote, repo, "ssh://localhost/x");
  git_remote_connect(remote, GIT_DIRECTION_FETCH, nullptr, nullptr, nullptr);
  return 0;
}
