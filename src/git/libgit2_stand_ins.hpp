// libgit2_stand_ins: what stands in for the parts of libgit2 that make connections, which
// git-meshlog never uses (see the .cpp).
#pragma once

namespace meshlog {

// Whether this process's libgit2 is Debian's, built with mbedTLS, whose set-up is stood in for.
bool libgit2_built_with_mbedtls();

// Whether libgit2's start-up has been through a stand-in: linked from the static archives, it
// skipped setting up TLS; linked shared, it loaded no CA certificates.
bool libgit2_skipped_tls_setup();

}  // namespace meshlog
