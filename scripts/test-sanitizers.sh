#!/usr/bin/env bash
# Builds git-meshlog and its tests with ASan and UBSan in ./build-sanitizers
# (scripts/build-sanitizers.sh) and runs the whole test suite there: the tests, and the
# git-meshlog binary the end-to-end tests run, fail on any memory error, leak or undefined
# behaviour. Extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build-sanitizers.sh --target git-meshlog meshlog_tests  # no benchmarks: they are not tests
# A finding ends the process with a report on stderr; --output-on-failure shows it.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan-suppressions.txt}"
cd build-sanitizers && ctest --output-on-failure -j"$(nproc)" "$@"
