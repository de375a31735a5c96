#include <dlfcn.h>

#include <catch2/catch.hpp>

#include "git/libgit2.hpp"
#include "git/start_libgit2.hpp"

namespace meshlog {
namespace {

TEST_CASE("start_libgit2: an mbedTLS libgit2 binds the stand-in that reads no CA bundle", "[git]") {
  // Only a libgit2 built with mbedTLS (Debian's) loads the bundle this way; with another TLS
  // library the stand-in is simply never called.
  if (!dlsym(RTLD_DEFAULT, "mbedtls_x509_crt_init")) {
    WARN("skipped: libgit2 is not built with mbedTLS");
    return;
  }
  CHECK(libgit2_loads_no_certificates());
}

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
