#include <git2.h>

#include <catch2/catch.hpp>
#include <string>

#include "git/libgit2.hpp"
#include "git/libgit2_stand_ins.hpp"
#include "git/start_libgit2.hpp"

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
extern "C" int __wrap_git_smart_subtransport_ssh(void** out, void* owner, void* param);

TEST_CASE("libgit2_stand_ins: the SSH transport fails with the stand-in's error", "[git]") {
  // Called as libgit2's smart transport calls it for an ssh:// remote. Not through
  // git_remote_connect: libgit2 1.5 then leaks the smart transport's two vectors when its
  // subtransport fails (git_transport_smart frees the transport but not them), as it does when
  // built without SSH. That libgit2 does call the stand-in, the link proves: its SSH transport
  // would need libssh2, which is not linked.
  Libgit2Session session;
  void* subtransport = &session;
  CHECK(__wrap_git_smart_subtransport_ssh(&subtransport, nullptr, nullptr) < 0);
  CHECK(subtransport == nullptr);
  const git_error* error = git_error_last();
  REQUIRE(error != nullptr);
  CHECK(std::string(error->message) == "git-meshlog does not build libgit2's SSH transport");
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
