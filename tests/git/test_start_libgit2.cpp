#include <git2.h>

#include <catch2/catch.hpp>
#include <string>

#include "git/libgit2.hpp"
#include "git/libgit2_stand_ins.hpp"
#include "git/start_libgit2.hpp"
#include "support/git_repo.hpp"

namespace meshlog {
namespace {

TEST_CASE("start_libgit2: an mbedTLS libgit2 starts through the stand-in", "[git]") {
  // Only a libgit2 built with mbedTLS (Debian's) sets up TLS this way; with another TLS library
  // the stand-in is simply never called.
  if (!libgit2_built_with_mbedtls()) {
    WARN("skipped: libgit2 is not built with mbedTLS");
    return;
  }
  Libgit2Session session;
  // Linked shared, the start-up reads the system's CA bundle only when there is one; a location
  // given explicitly is read by the same function, so the stand-in is called whatever this
  // machine has. Linked from the archives, TLS was not set up, and the option fails cleanly.
  const int set =
      git_libgit2_opts(GIT_OPT_SET_SSL_CERT_LOCATIONS, MESHLOG_SOURCE_DIR "/README.md", nullptr);
  CHECK(libgit2_skipped_tls_setup());
#ifdef MESHLOG_LIBGIT2_STATIC
  CHECK(set < 0);
  const git_error* error = git_error_last();
  REQUIRE(error != nullptr);
  CHECK(std::string(error->message) == "git-meshlog does not build libgit2's TLS streams");
#else
  (void)set;
#endif
}

#ifdef MESHLOG_LIBGIT2_STATIC
TEST_CASE("libgit2_stand_ins: an SSH remote fails with the stand-in's error, before connecting",
          "[git]") {
  // The SSH transport is created when the remote connects, before any network: so this test
  // makes no connection whatever the machine has.
  test::GitRepo dir;
  Libgit2Session session;
  git_repository* repo = nullptr;
  REQUIRE(git_repository_open(&repo, dir.dir().c_str()) == 0);
  git_remote* remote = nullptr;
  REQUIRE(git_remote_create_anonymous(&remote, repo, "ssh://git-meshlog.invalid/x.git") == 0);
  CHECK(git_remote_connect(remote, GIT_DIRECTION_FETCH, nullptr, nullptr, nullptr) < 0);
  const git_error* error = git_error_last();
  REQUIRE(error != nullptr);
  CHECK(std::string(error->message) == "git-meshlog does not build libgit2's SSH transport");
  git_remote_free(remote);
  git_repository_free(repo);
}
#endif

TEST_CASE("start_libgit2: libgit2 starts, and starts again, although no CA bundle is read",
          "[git]") {
  // Each first init after the last shutdown runs libgit2's TLS start-up, which reads the bundle.
  for (int round = 0; round < 2; ++round) {
    Libgit2Session* session = nullptr;
    REQUIRE_NOTHROW(session = new Libgit2Session);
    delete session;
  }
}

}  // namespace
}  // namespace meshlog
