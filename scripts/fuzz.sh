#!/usr/bin/env bash
# Runs every libFuzzer target (fuzz/*.cpp, built in ./build-sanitizers with ASan and UBSan by
# scripts/build-sanitizers.sh) for a bounded time from its seed corpus tests/fuzz/<target>/,
# with its dictionary tests/fuzz/<target>.dict when there is one, as many at once as there are
# cores. Prints one line per target: executions, seconds, executions per second, corpus size. Inputs libFuzzer finds new
# coverage for go to build-sanitizers/fuzz-corpus/<target>/ (the tree is not written); a crash,
# leak, UB report, timeout or out-of-memory leaves its input in build-sanitizers/fuzz-findings/
# and the script exits 1 after printing the report.
#
#   scripts/fuzz.sh [<seconds per target, default 45>] [<target>...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-45}
shift $(( $# > 0 ? 1 : 0 ))
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for src in fuzz/*.cpp; do targets+=("$(basename "$src" .cpp)"); done
fi
scripts/build-sanitizers.sh --target "${targets[@]/#/fuzz-}" >/dev/null
out=build-sanitizers
mkdir -p "$out/fuzz-findings" "$out/fuzz-logs"

run_target() {
  local t=$1 dict=()
  mkdir -p "$out/fuzz-corpus/$t"
  if [ -f "tests/fuzz/$t.dict" ]; then dict=(-dict="tests/fuzz/$t.dict"); fi
  # -timeout: one input past 30 s is a finding (fuzz-assimp's guard gives up after 10 s);
  # -rss_limit_mb: the 2-core, 24 GiB machine runs two targets at once.
  "$out/fuzz-$t" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$out/fuzz-findings/$t-" "${dict[@]}" "$out/fuzz-corpus/$t" "tests/fuzz/$t" \
    >"$out/fuzz-logs/$t.log" 2>&1
}

failed=()
running=0
declare -A pid_of
for t in "${targets[@]}"; do
  if [ "$running" -ge "$(nproc)" ]; then wait -n || true; running=$((running - 1)); fi
  run_target "$t" &
  pid_of[$t]=$!
  running=$((running + 1))
done
for t in "${targets[@]}"; do
  log="$out/fuzz-logs/$t.log"
  if ! wait "${pid_of[$t]}"; then failed+=("$t"); fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  corpus=$(find "$out/fuzz-corpus/$t" "tests/fuzz/$t" -type f | wc -l)
  printf 'fuzz-%-12s %9s executions in %s s (%s/s), corpus %s files\n' "$t" "${execs:-?}" \
    "$seconds" "${rate:-?}" "$corpus"
done
for t in "${failed[@]}"; do
  echo "error: fuzz-$t found a problem; its report:" >&2
  tail -60 "$out/fuzz-logs/$t.log" >&2
done
[ ${#failed[@]} -eq 0 ]
