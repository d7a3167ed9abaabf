#!/usr/bin/env bash
# Instructions per scan (callgrind, load-independent) of our ND step, our filter +
# navigator and MRPT's CHolonomicND::navigate(), per log: one callgrind run per
# measured function (--toggle-collect on nd_vs_mrpt's noinline entry points).
# Usage: tests/bench/mrpt/count_nd_vs_mrpt.sh BINARY [--mrpt-obstacles disc|range] LOG...
set -euo pipefail
binary=$1
shift
mode=()
if [ "${1:-}" = "--mrpt-obstacles" ]; then
  mode=(--mrpt-obstacles "$2")
  shift 2
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
count() {  # count FUNCTION LOG: total instructions inside FUNCTION over the log
  valgrind --tool=callgrind --callgrind-out-file="$out/cg" --toggle-collect="$1" \
    "$binary" --passes 1 "${mode[@]}" "$2" >"$out/stdout" 2>"$out/stderr" || {
    cat "$out/stderr" >&2; exit 1; }
  awk '/^summary:/ {print $2}' "$out/cg"
}
printf '%-6s %5s %10s %10s %10s %9s %9s\n' log scans ND_Ir filt+nav MRPT_Ir MRPT/ND MRPT/f+n
for log in "$@"; do
  nd=$(count pasillo_bench_nd_step "$log")
  pipe=$(count pasillo_bench_pipeline_step "$log")
  mrpt=$(count pasillo_bench_mrpt_navigate "$log")
  name=$(awk 'NR == 3 {print $1}' "$out/stdout")
  scans=$(awk 'NR == 3 {print $2}' "$out/stdout")
  awk -v n="$name" -v s="$scans" -v a="$nd" -v b="$pipe" -v c="$mrpt" 'BEGIN {
    printf "%-6s %5d %10d %10d %10d %8.2fx %8.2fx\n", n, s, a / s, b / s, c / s, c / a, c / b }'
done
