#!/usr/bin/env bash
# Installs Debian's clang 14 with its sanitizer and libFuzzer runtimes (scripts/install-deps.sh
# --sanitizers) and builds git-meshlog, its tests and its fuzz targets in ./build-sanitizers with
# AddressSanitizer (leak checking included), UndefinedBehaviorSanitizer and libFuzzer's coverage
# instrumentation (-DMESHLOG_FUZZ=ON). Extra arguments go to cmake --build (--target ...).
# Used by scripts/test-sanitizers.sh and scripts/fuzz.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh --sanitizers
# RelWithDebInfo at -O1 and without -DNDEBUG: asserts stay on, stack traces stay readable.
cmake -S . -B build-sanitizers -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1" -DMESHLOG_FUZZ=ON >/dev/null
cmake --build build-sanitizers -j"$(nproc)" "$@"
