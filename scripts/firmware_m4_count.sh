#!/usr/bin/env bash
# Instructions per scan of the Cortex-M4 image: the standalone image in qemu
# with -icount shift=0 (1 instruction = 1 ns of virtual time) on
# pasillo-urg-emulator replaying LOG; the firmware times its decode (raw ->
# metres -> median filter) and navigation (drift + axis + ND + yaw + PWM)
# activations on a 25 MHz timer and reports them per scan on its debug UART.
# Prints mean, median, min and max over the first SCANS scans (default: one
# pass of the log) and the image's arm-none-eabi-size.
#   scripts/firmware_m4_count.sh BUILD_DIR LOG [SCANS] [SCAN_PERIOD_MS]
# SCAN_PERIOD_MS (default 800): the emulator's scan period; qemu's UART takes
# ~1.6 KB/s of host time under -icount here, and the session gives up a scan
# after 1 s (docs/FIRMWARE.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$1" && pwd)
log=$2
scans=${3:-}
period=${4:-800}
"$root/scripts/firmware_m4.sh" "$root" "$build/firmware-m4" >/dev/null
run=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$run"
}
trap cleanup EXIT
"$build/bin/pasillo-urg-emulator" --log "$log" --pty-link "$run/urg" --baud 115200 \
  --scan-period-ms "$period" >"$run/urg.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do [[ -e $run/urg ]] && break; sleep 0.1; done
# Default: the log's scan count, from the emulator's first line "(756 scans, ...)".
[[ -n $scans ]] || scans=$(sed -n 's/.*(\([0-9]*\) scans.*/\1/p' "$run/urg.out")
"$root/scripts/firmware_qemu.sh" --icount shift=0 --link none --laser "$run/urg" --mode standalone \
  --images "$build/firmware-m4" --debug-log "$run/debug.log" >/dev/null 2>&1 &
pids+=($!)
echo "counting $scans scans of $(basename "$log") (one per $period ms of the emulator)..." >&2
while [[ $(grep -c '^scan ' "$run/debug.log" 2>/dev/null || true) -lt $scans ]]; do sleep 2; done
grep '^calibration' "$run/debug.log"
grep '^scan ' "$run/debug.log" | head -n "$scans" >"$run/scans"
field() { sed -n "s/.* $1=\([0-9]*\).*/\1/p" "$run/scans"; }
mean() { awk '{ s += $1 } END { printf "%.0f", s / NR }'; }
field total_ns | sort -n | awk -v name="$(basename "$log")" '
  { t[NR] = $1; s += $1 }
  END { printf "instructions per scan (%s, %d scans, -icount shift=0): mean %.0f median %d min %d max %d\n",
        name, NR, s / NR, t[int((NR + 1) / 2)], t[1], t[NR] }'
echo "  decode (raw -> metres -> median filter) mean $(field decode_ticks | mean) ticks," \
  "navigation (drift + axis + ND + yaw + PWM) mean $(field nav_ticks | mean) ticks (40 ns each);" \
  "interrupts inside the timed spans: $(field irqs | awk '{ s += $1 } END { print s + 0 }')"
arm-none-eabi-size "$build/firmware-m4/firmware_m4_standalone.elf"
