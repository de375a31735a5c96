#!/usr/bin/env bash
# bench/startup.sh: what a git-meshlog process costs before it reads anything — the libraries it
# links and git_libgit2_init — measured on stand-alone programs that link the same Debian
# libraries and do nothing else, against `git-meshlog --version` itself (which links libgit2
# from its static archives without its TLS, SSH and Negotiate code, and not Assimp:
# CMakeLists.txt, git/libgit2_stand_ins, io/assimp_library).
#
#   bench/startup.sh [runs]
#
# Builds the programs in a temporary folder (g++, the installed libgit2 and Assimp headers), runs
# each `runs` times (default 50) and prints the mean wall time per run in ms.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-50}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/empty.cpp" <<'CPP'
int main() { return 0; }
CPP
cat >"$tmp/git.cpp" <<'CPP'
#include <git2.h>
int main(int argc, char**) { if (argc > 1) git_libgit2_init(); return 0; }
CPP
# git-meshlog's stand-in for mbedTLS's CA bundle reader (git/start_libgit2.cpp).
cat >"$tmp/git_no_ca.cpp" <<'CPP'
#include <git2.h>
extern "C" int mbedtls_x509_crt_parse_file(void*, const char*) { return -0x2900; }
int main(int argc, char**) { if (argc > 1) git_libgit2_init(); return 0; }
CPP
cat >"$tmp/assimp.cpp" <<'CPP'
#include <assimp/Importer.hpp>
#include <git2.h>
int main(int argc, char**) {
  if (argc > 2) Assimp::Importer importer;
  if (argc > 1) git_libgit2_init();
  return 0;
}
CPP
g++ -O2 "$tmp/empty.cpp" -o "$tmp/empty"
g++ -O2 "$tmp/git.cpp" -o "$tmp/git" -lgit2
g++ -O2 "$tmp/git_no_ca.cpp" -o "$tmp/git_no_ca" -lgit2
g++ -O2 "$tmp/assimp.cpp" -o "$tmp/assimp" -Wl,--no-as-needed -lgit2 -lassimp
# libgit2 from its static archives with git/libgit2_stand_ins, as git-meshlog links it
# (CMakeLists.txt): no TLS, SSH or Negotiate code, nor the libraries they need.
wraps=()
for s in git_mbedtls_stream_global_init git_mbedtls_stream_new git_mbedtls_stream_wrap \
  git_mbedtls__set_cert_location git_transport_ssh_global_init git_smart_subtransport_ssh \
  git_http_auth_negotiate; do wraps+=("-Wl,--wrap=$s"); done
g++ -O2 -std=c++20 -DMESHLOG_LIBGIT2_STATIC=1 -Isrc "$tmp/git.cpp" src/git/libgit2_stand_ins.cpp \
  -o "$tmp/git_static" "${wraps[@]}" -Wl,-Bstatic -lgit2 -lmbedcrypto -lhttp_parser -lpcre2-8 -lz \
  -Wl,-Bdynamic -lrt
# The C++ run-time alone (OpenMesh needs it, git-meshlog links it anyway), then with OpenMesh.
g++ -O2 "$tmp/empty.cpp" -o "$tmp/cxx" -Wl,--no-as-needed -lstdc++ -lm
g++ -O2 "$tmp/empty.cpp" -o "$tmp/openmesh" -Wl,--no-as-needed -lOpenMeshCore
mean_ms() {  # command...: mean wall ms over $runs runs
  local start end
  start=$(date +%s%N)
  for ((i = 0; i < runs; i++)); do "$@" >/dev/null; done
  end=$(date +%s%N)
  echo $(((end - start) / runs / 1000)) | awk '{ printf "%.1f", $1 / 1000 }'
}
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-48s %8s\n' "program" "ms/run"
printf '%-48s %8s\n' "empty" "$(mean_ms "$tmp/empty")"
printf '%-48s %8s\n' "linking libgit2" "$(mean_ms "$tmp/git")"
printf '%-48s %8s\n' "linking libgit2, git_libgit2_init" "$(mean_ms "$tmp/git" x)"
printf '%-48s %8s\n' "linking libgit2, git_libgit2_init, no CA file" "$(mean_ms "$tmp/git_no_ca" x)"
printf '%-48s %8s\n' "libgit2 archives and stand-ins, git_libgit2_init" "$(mean_ms "$tmp/git_static" x)"
printf '%-48s %8s\n' "linking the C++ run-time" "$(mean_ms "$tmp/cxx")"
printf '%-48s %8s\n' "linking OpenMesh (and the C++ run-time)" "$(mean_ms "$tmp/openmesh")"
printf '%-48s %8s\n' "linking libgit2 and Assimp" "$(mean_ms "$tmp/assimp")"
printf '%-48s %8s\n' "linking libgit2 and Assimp, git_libgit2_init" "$(mean_ms "$tmp/assimp" x)"
if [ -x build/git-meshlog ]; then
  printf '%-48s %8s\n' "git-meshlog --version" "$(mean_ms build/git-meshlog --version)"
fi
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
