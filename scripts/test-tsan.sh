#!/usr/bin/env bash
# Builds the tests with ThreadSanitizer (clang 14, -DMESHLOG_TSAN=ON) in ./build-tsan and runs the
# tests of the analysis that runs on several threads (util/parallel.hpp): the real histories, the
# thread-count tests, changed_regions from several threads and the weld partitioned over threads,
# `runs` times each in a random order, the first run on one core (taskset)
# and the others on all, so that the threads interleave differently. Any data race report fails
# the run. Extra arguments replace the default Catch2 test spec.
#
#   scripts/test-tsan.sh [<runs, default 3>] [<Catch2 test spec>...]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
shift $(( $# > 0 ? 1 : 0 ))
specs=("$@")
if [ ${#specs[@]} -eq 0 ]; then
  # Catch2 v2: a comma is "or"; the thread tests' names hold commas, so they are given by prefix.
  specs=("[real],analyze: the same timeline on one thread*,parallel_for:*,changed_regions:*,weld_positions:*")
fi
scripts/install-deps.sh --sanitizers
# RelWithDebInfo at -O1, asserts on, as in scripts/build-sanitizers.sh.
cmake -S . -B build-tsan -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1" -DMESHLOG_TSAN=ON >/dev/null
cmake --build build-tsan -j"$(nproc)" --target meshlog_tests
# halt_on_error: the first race ends the run, with both stacks on stderr; exitcode 66 tells a
# race from a failed assertion.
export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:exitcode=66}"
for run in $(seq 1 "$runs"); do
  cores=()
  if [ "$run" -eq 1 ] && [ "$(nproc)" -gt 1 ]; then cores=(taskset -c 0); fi
  echo "tsan: run $run of $runs${cores:+ on one core}"
  "${cores[@]}" build-tsan/meshlog_tests --order rand --rng-seed "$run" "${specs[@]}"
done
