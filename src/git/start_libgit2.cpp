// Based on: libgit2 1.5's src/libgit2/streams/mbedtls.c (git_mbedtls_stream_global_init loads the
// compiled-in CA bundle on every git_libgit2_init), and ELF symbol interposition: a symbol the
// executable exports is bound before the same symbol of the libraries it loads (ld.so(8)).
#include "git/start_libgit2.hpp"

#include <dlfcn.h>
#include <git2.h>

#include "git/libgit2.hpp"
#include "git/libgit2_allocator.hpp"

// Debian's libgit2 is built with mbedTLS, and its git_libgit2_init parses the system's whole CA
// bundle (/etc/ssl/certs/ca-certificates.crt, ~140 certificates): 56 M instructions and about
// 4 ms of every git-meshlog process (a warm log of a small history takes under 30 ms), for
// HTTPS that git-meshlog never does: what has to be fetched (a partial clone's blobs, LFS
// objects) is fetched by running git itself. So this executable defines the mbedTLS function
// libgit2 reads the bundle with, and reads nothing: libgit2 then starts with no CA
// certificates, and an HTTPS connection it were asked to make would fail certificate checks
// (it fails closed). libgit2's start-up accepts a bundle that cannot be read. A libgit2 built
// with another TLS library never calls it.
extern "C" int mbedtls_x509_crt_parse_file(void* chain, const char* path) {
  (void)chain;
  (void)path;
  return -0x2900;  // MBEDTLS_ERR_X509_FILE_IO_ERROR: "read/write of file failed"
}

namespace meshlog {

void start_libgit2() {
  check(git_libgit2_init(), "initialising libgit2");
  // The first init has set the default allocator, and libgit2 1.5 allocates nothing before it.
  static const int allocator_set = git_libgit2_opts(GIT_OPT_SET_ALLOCATOR, libgit2_allocator());
  (void)allocator_set;
  // Objects are read as git cat-file reads them, without hashing each again: every version of
  // the model is read, and re-hashing them cost as much as parsing them (a corrupt blob still
  // fails to parse, as a frame with its error).
  git_libgit2_opts(GIT_OPT_ENABLE_STRICT_HASH_VERIFICATION, 0);
}

bool libgit2_loads_no_certificates() {
  return dlsym(RTLD_DEFAULT, "mbedtls_x509_crt_parse_file") ==
         reinterpret_cast<void*>(&mbedtls_x509_crt_parse_file);
}

}  // namespace meshlog
