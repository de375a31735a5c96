// Based on: libgit2 1.5's src/libgit2/libgit2.c (git_libgit2_init runs every module's global
// init), streams/mbedtls.c (git_mbedtls_stream_global_init seeds mbedTLS's random generator and
// loads the compiled-in CA bundle), streams/tls.c, transports/ssh.c, transports/auth_negotiate.c
// (the functions stood in for, and the errors libgit2 gives when built without TLS, SSH or
// GSSAPI), ld(1)'s --wrap, and ELF symbol interposition: a symbol the executable exports is bound
// before the same symbol of the libraries it loads.
//
// git-meshlog never has libgit2 make a connection: what has to be fetched (a partial clone's
// blobs, LFS objects) is fetched by running git itself. But Debian's libgit2 brings HTTPS
// (mbedTLS), SSH (libssh2 and OpenSSL) and HTTP Negotiate (GSSAPI, Kerberos), and sets up the first
// two in every git_libgit2_init: mbedTLS parses the system's whole CA bundle
// (/etc/ssl/certs/ca-certificates.crt, ~140 certificates: 56 M instructions, about 4 ms) and
// gathers entropy, libssh2 starts OpenSSL. Loading those libraries, relocating OpenSSL's tables
// and setting them up cost about 5 ms of a process whose warm log of a small history takes 8.
#include "git/libgit2_stand_ins.hpp"

#include <dlfcn.h>
#include <git2.h>

#include <atomic>

namespace {
std::atomic<bool> tls_skipped{false};
}  // namespace

#ifdef MESHLOG_LIBGIT2_STATIC
// Linked from the static archives (CMakeLists.txt), libgit2's calls between its own objects go
// through the linker's --wrap to the functions below, so the objects of libgit2 that hold its TLS
// stream, its SSH transport and its Negotiate authentication are never linked, nor mbedTLS's TLS,
// libssh2, OpenSSL or GSSAPI. Each stand-in fails as libgit2 does when built without that
// library, with an error that says why. (The build checks that the program links so; were these
// names to change in another libgit2, it links the shared libgit2 instead.)
namespace {
int unavailable(int error_class, const char* what) {
  git_error_set_str(error_class, what);
  return -1;
}
}  // namespace

extern "C" {
int __wrap_git_mbedtls_stream_global_init(void) {
  tls_skipped.store(true, std::memory_order_relaxed);
  return 0;
}
int __wrap_git_mbedtls_stream_new(void** out, const char*, const char*) {
  *out = nullptr;
  return unavailable(GIT_ERROR_SSL, "git-meshlog does not build libgit2's TLS streams");
}
int __wrap_git_mbedtls_stream_wrap(void** out, void*, const char*) {
  *out = nullptr;
  return unavailable(GIT_ERROR_SSL, "git-meshlog does not build libgit2's TLS streams");
}
int __wrap_git_mbedtls__set_cert_location(const char*, const char*) {
  return unavailable(GIT_ERROR_SSL, "git-meshlog does not build libgit2's TLS streams");
}
int __wrap_git_transport_ssh_global_init(void) {
  return 0;
}
int __wrap_git_smart_subtransport_ssh(void** out, void*, void*) {
  *out = nullptr;
  return unavailable(GIT_ERROR_INVALID, "git-meshlog does not build libgit2's SSH transport");
}
int __wrap_git_http_auth_negotiate(void** out, const void*) {
  *out = nullptr;
  return unavailable(GIT_ERROR_NET,
                     "git-meshlog does not build libgit2's Negotiate authentication");
}
}  // extern "C"
#else
// Linked shared, the executable stands in for the mbedTLS function libgit2 reads the bundle
// with, and reads nothing: libgit2 then starts with no CA certificates, and an HTTPS connection
// it were asked to make would fail certificate checks (it fails closed). libgit2's start-up
// accepts a bundle that cannot be read. A libgit2 built with another TLS library never calls it.
extern "C" int mbedtls_x509_crt_parse_file(void* chain, const char* path) {
  (void)chain;
  (void)path;
  tls_skipped.store(true, std::memory_order_relaxed);
  return -0x2900;  // MBEDTLS_ERR_X509_FILE_IO_ERROR: "read/write of file failed"
}
#endif

namespace meshlog {

bool libgit2_skipped_tls_setup() {
  return tls_skipped.load(std::memory_order_relaxed);
}

bool libgit2_built_with_mbedtls() {
#ifdef MESHLOG_LIBGIT2_STATIC
  return true;  // the build checked that the archives link with these stand-ins
#else
  return dlsym(RTLD_DEFAULT, "mbedtls_x509_crt_init") != nullptr;
#endif
}

}  // namespace meshlog
