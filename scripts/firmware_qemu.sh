#!/usr/bin/env bash
# pasillo-firmware-qemu: the Cortex-M4 firmware image (firmware/port/mps2_an386,
# built by scripts/firmware_m4.sh) in qemu-system-arm's mps2-an386, standing
# in for pasillo-firmware-host with the same options: UART0 (link) on the
# --link serial device or pty, UART1 (laser) on --laser, UART2 (debug) read
# here. The board has no PWM output; the firmware reports each pulse change
# on the debug UART and this script writes the host port's PWM log from it
# (t_s,pulse_us, t_s = wall-clock time of the report). The whole debug
# output (emulated-time pulse, failsafe and per-scan cost lines) goes to
# --debug-log. The board's clock is qemu's virtual clock: host time by
# default (processor in the loop, with the gateway's real-time set-points),
# or with --icount shift=0 one instruction = 1 ns (instruction counts; the
# virtual clock then runs behind the host's).
#
#   firmware_qemu.sh --link DEV [--laser DEV] [--mode companion|standalone]
#                    [--pwm-log FILE] [--debug-log FILE] [--images DIR] [--baud N]
#                    [--icount SPEC]   (default $PASILLO_QEMU_ICOUNT, empty: off)
#   --link none / --laser none: the UART unconnected
#   --images: the images' directory (default $PASILLO_FIRMWARE_M4_DIR or
#             ${PASILLO_BUILD_DIR:-build}/firmware-m4)
# The image's configuration is compiled in (FirmwareConfig's defaults, those
# of deploy/config/firmware.yaml): --config and --link-key are refused.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
me=pasillo-firmware-qemu
images=${PASILLO_FIRMWARE_M4_DIR:-${PASILLO_BUILD_DIR:-$root/build}/firmware-m4}
link="" laser="" mode=companion pwm_log=/dev/null debug_log=${PASILLO_QEMU_DEBUG_LOG:-/dev/null}
icount=${PASILLO_QEMU_ICOUNT:-}
usage_error() { echo "$me: $1" >&2; exit 2; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --link) link=$2; shift 2 ;;
    --laser) laser=$2; shift 2 ;;
    --mode) mode=$2; shift 2 ;;
    --pwm-log) pwm_log=$2; shift 2 ;;
    --debug-log) debug_log=$2; shift 2 ;;
    --images) images=$2; shift 2 ;;
    --icount) icount=$2; shift 2 ;;
    --baud) shift 2 ;;  # ptys carry any rate; the UARTs' divisors are the firmware's
    --config|--link-key) usage_error "option $1: the image's configuration is compiled in" ;;
    -h|--help) sed -n '2,24p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) usage_error "unknown option $1" ;;
  esac
done
[[ -n $link ]] || usage_error "--link DEVICE is required"
[[ $mode == companion || $mode == standalone ]] || usage_error "option --mode: companion or standalone"
[[ $mode == companion || -n $laser ]] || usage_error "standalone mode needs --laser DEVICE"
image=$images/firmware_m4_$mode.elf
[[ -f $image ]] || usage_error "no image $image (scripts/firmware_m4.sh builds it)"
for dev in "$link" ${laser:+"$laser"}; do
  [[ $dev == none || -e $dev ]] || usage_error "no such device $dev"
done

run=$(mktemp -d "${TMPDIR:-/tmp}/pasillo-fw-qemu.XXXXXX")
mkfifo "$run/debug"
# "none": an unconnected UART (e.g. no gateway while counting instructions).
link_dev=(-chardev "serial,id=link,path=$link")
[[ $link == none ]] && link_dev=(-chardev null,id=link)
laser_dev=(-chardev null,id=laser)
[[ -n $laser && $laser != none ]] && laser_dev=(-chardev "serial,id=laser,path=$laser")
qemu_pid=''
stop() {
  [[ -n $qemu_pid ]] && kill "$qemu_pid" 2>/dev/null && wait "$qemu_pid" 2>/dev/null
  rm -rf "$run"
  exit 0
}
trap stop TERM INT

# Debug lines: copied to --debug-log; "pwm" lines also become PWM log rows.
read_debug() {
  local line pulse booted=0
  exec 3>"$debug_log"  # a fresh log per run (readers follow it from the start)
  while IFS= read -r line; do
    echo "$line" >&3
    case "$line" in
      boot\ *)
        printf 't_s,pulse_us\n' >"$pwm_log"
        echo "$me: $image, $line, link $link${laser:+, laser $laser}"
        booted=1 ;;
      pwm\ *)
        pulse=${line#* pulse_us=}
        pulse=${pulse%% *}
        [[ $booted == 1 ]] && printf '%s,%s\n' "$EPOCHREALTIME" "$pulse" >>"$pwm_log" ;;
      boot_failed*) echo "$me: $line" >&2 ;;
    esac
  done <"$run/debug"
}
read_debug &
reader_pid=$!
qemu-system-arm -M mps2-an386 -nographic -monitor none ${icount:+-icount "$icount"} -kernel "$image" \
  "${link_dev[@]}" "${laser_dev[@]}" -chardev "file,id=debug,path=$run/debug" \
  -serial chardev:link -serial chardev:laser -serial chardev:debug </dev/null &
qemu_pid=$!
status=0
wait "$qemu_pid" || status=$?
qemu_pid=''
wait "$reader_pid" 2>/dev/null || true
rm -rf "$run"
echo "$me: qemu exited with status $status" >&2
exit "$status"
