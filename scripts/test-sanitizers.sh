#!/usr/bin/env bash
# Builds git-meshlog and its tests with ASan and UBSan in ./build-sanitizers
# (scripts/build-sanitizers.sh) and runs the whole test suite there: the tests, and the
# git-meshlog binary the end-to-end tests run, fail on any memory error, leak or undefined
# behaviour. Then checks that this clang build generates the same fixtures, byte for byte, as
# the gcc build in ./build (scripts/build.sh): the sequences must not depend on the compiler
# (fixtures/draw_vec3.hpp says how they did). Extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
# No benchmarks: they are not tests.
scripts/build-sanitizers.sh --target git-meshlog meshlog_tests meshlog-fixtures
# A finding ends the process with a report on stderr; --output-on-failure shows it.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan-suppressions.txt}"
(cd build-sanitizers && ctest --output-on-failure -j"$(nproc)" "$@")

if [ ! -x build/meshlog-fixtures ]; then
  echo "test-sanitizers: no gcc build in build/ (scripts/build.sh): fixtures not compared" >&2
  exit 0
fi
# Sequences that draw every random value the generator has: moves, turns, added parts, model
# transforms, dents, stretches, copies.
out=build-sanitizers/fixtures-compare
rm -rf "$out"
gen() { "$build/meshlog-fixtures" "$out/$build/$1" "${@:2}" >/dev/null; }
for build in build build-sanitizers; do
  gen a --seed 10 --parts 40 --frames 5 --base furniture --edits turn,move,dent,stretch,add,remove
  gen b --seed 3 --parts 30 --frames 8 --base building \
    --edits transform_model,turn,turn_twins,move_twin,add,move
  gen c --seed 7 --parts 30 --frames 8
  gen d --seed 5 --parts 30 --frames 8 --base building \
    --edits move_resize,refine_move,duplicate,repeated_copy,instance,hide
done
if ! diff -rq "$out/build" "$out/build-sanitizers"; then
  echo "error: gcc (build/) and clang (build-sanitizers/) generate different fixtures" >&2
  exit 1
fi
echo "test-sanitizers: gcc and clang generate the same fixtures ($(find "$out/build" -type f | wc -l) files)"
