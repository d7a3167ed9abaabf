#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan, the libraries they link
# instrumented too) and runs each for a bounded time from its seed corpus in
# tests/fuzz/corpus/<name without fuzz_>. Prints one line per target: executions,
# coverage (libFuzzer's cov: edges and ft: features) and corpus size.
# Usage: scripts/fuzz.sh BUILD_DIR SECONDS_PER_TARGET [TARGET...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/build/fuzz}
seconds=${2:-10}
shift $(($# < 2 ? $# : 2))
CC=clang CXX=clang++ cmake -S "$root" -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPASILLO_BUILD_FUZZERS=ON -DPASILLO_BUILD_TESTS=OFF -DPASILLO_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$out" -j 2 --target tests/fuzz/all >/dev/null
status=0
if [ $# -gt 0 ]; then
  fuzzers=()
  for name in "$@"; do fuzzers+=("$out/tests/fuzz/$name"); done
else
  fuzzers=("$out"/tests/fuzz/fuzz_*)
fi
for fuzzer in "${fuzzers[@]}"; do
  [ -x "$fuzzer" ] || continue
  name=$(basename "$fuzzer")
  corpus="$out/corpus/$name"
  mkdir -p "$corpus"
  seeds="$root/tests/fuzz/corpus/${name#fuzz_}"
  [ -d "$seeds" ] || seeds="$root/tests/fuzz/corpus/$name"
  args=("$corpus")
  [ -d "$seeds" ] && args+=("$seeds")
  if ! "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$out/" -print_final_stats=1 "${args[@]}" 2>"$out/$name.log"; then
    status=1
    tail -40 "$out/$name.log"
    echo "fuzz: $name FAILED: crash input saved under $out/ (make it a regression test)"
  else
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/$name.log")
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$out/$name.log")
    last=$(grep -E '^#[0-9]+' "$out/$name.log" | tail -1)
    cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
    ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
    corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9]*[a-zA-Z]*\).*/\1/p' <<<"$last")
    echo "fuzz: $name ${seconds}s executions=$execs exec/s=$rate cov=$cov ft=$ft corpus=$corp"
  fi
done
exit $status
