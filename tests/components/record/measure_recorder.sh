#!/usr/bin/env bash
# The recorder's cost at RATE Hz x READINGS-reading scans, per compression: CPU
# (utime + stime of the recorder process over the run, per second), MB/s and MB
# per minute written. Loopback DDS on a domain of its own; the load average is
# printed first (the figures depend on what else runs).
#   measure_recorder.sh BUILD_DIR [SECONDS] [RATE] [READINGS]
set -euo pipefail
build=${1:?usage: measure_recorder.sh BUILD_DIR [SECONDS] [RATE] [READINGS]}
seconds=${2:-60} rate=${3:-40} readings=${4:-1081}
export ROS_DOMAIN_ID=${ROS_DOMAIN_ID:-219}
export PASILLO_PROFILES_DIR=$(cd "$(dirname "$0")/../../.." && pwd)/deploy/profiles
dir=$(mktemp -d /tmp/pasillo-measure.XXXXXX)
trap 'rm -rf "$dir"' EXIT
ticks=$(getconf CLK_TCK)
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores; ${seconds} s at ${rate} Hz x ${readings} readings"
for compression in zstd lz4 none; do
  "$build/bin/pasillo" record --topics /scan --compression "$compression" -o "$dir/$compression.mcap" \
    > "$dir/$compression.out" 2> "$dir/$compression.err" &
  rec=$!
  sleep 1
  cpu0=$(awk '{print $14 + $15}' "/proc/$rec/stat")
  "$build/tests/components/record/record_bench_source" --rate-hz "$rate" --readings "$readings" \
    --duration-s "$seconds" > /dev/null
  cpu1=$(awk '{print $14 + $15}' "/proc/$rec/stat")
  kill -INT "$rec"
  wait "$rec"
  bytes=$(stat -c %s "$dir/$compression.mcap")
  written=$(awk '$1 == "/scan" {print $4}' "$dir/$compression.out")
  awk -v c="$compression" -v t0="$cpu0" -v t1="$cpu1" -v hz="$ticks" -v s="$seconds" -v b="$bytes" -v n="$written" \
    'BEGIN { printf "%-5s cpu %.1f%% of a core (%.1f ms/s), %.3f MB/s, %.1f MB/min, %s scans\n",
             c, 100 * (t1 - t0) / hz / s, 1000 * (t1 - t0) / hz / s, b / 1e6 / s, 60 * b / 1e6 / s, n }'
done
