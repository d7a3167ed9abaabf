#!/usr/bin/env bash
# The flight demo: builds pasillo, then `pasillo launch deploy/launch/flight_demo.yaml`
# flies a simulated F450 through a scenario in real time with the real chain
# (laser driver, median filter, ND navigator, gateway over the firmware's UART)
# and a headless viewer recording it; prints the outcome, the flight time, the
# minimum clearance and where the video, snapshot and trajectory are.
#
#   scripts/demo.sh [--scenario gallery|gap|FILE] [--seed N] [--method nd|axis|potential]
#                   [--standalone] [--firmware qemu] [--out DIR]
#   --standalone: the firmware flies on its own (its SCIP session, filter and
#   navigator with deploy/config/navigator.yaml; flight_demo_standalone.yaml)
#   --firmware qemu: the firmware is the Cortex-M4 image in qemu's mps2-an386
#   (flight_demo_qemu.yaml: companion mode, no viewer; its debug log in --out)
#   scripts/demo.sh offline [nd|axis|potential]   # the old demo: ND offline over exp1.dat
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${PASILLO_BUILD_DIR:-$root/build}
shared=${PASILLO_SHARED_DIR:-$root/../shared}

build_targets() {
  bash "$root/scripts/setup.sh" >/dev/null
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build "$build" -j "$(nproc)" --target "$@" >/dev/null
}

if [[ "${1:-}" == "offline" ]]; then
  build_targets pasillo
  exec "$build/bin/pasillo" nav offline --method "${2:-nd}" \
    "$shared/data/real/urg04lx-breezyslam/exp1.dat"
fi

scenario=two_obstacles
seed=1
method=nd
standalone=0
firmware=sim  # the firmware app inside pasillo-sim; qemu: the Cortex-M4 image in qemu
out=$root/out/flight  # /out/ is in .gitignore
while [[ $# -gt 0 ]]; do
  case "$1" in
    --scenario) scenario=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --method) method=$2; shift 2 ;;
    --standalone) standalone=1; shift ;;
    --firmware) firmware=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "demo.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
if [[ "$scenario" != */* && "$scenario" != *.yaml ]]; then
  scenario=$root/sim/scenarios/$scenario.yaml
fi
if [[ ! -f "$scenario" ]]; then
  echo "demo.sh: --scenario $scenario: no such file" >&2
  exit 2
fi
mkdir -p "$out"
out=$(cd "$out" && pwd)

if [[ $firmware != sim && $firmware != qemu ]]; then
  echo "demo.sh: --firmware sim or qemu" >&2
  exit 2
fi
if [[ $firmware == qemu ]]; then
  if [[ $standalone == 1 ]]; then
    echo "demo.sh: --firmware qemu flies companion mode (the simulator takes the image's pulse)" >&2
    exit 2
  fi
  build_targets pasillo pasillo-sim pasillo-laser pasillo-filter pasillo-navigator \
    pasillo-gateway firmware-m4
else
  build_targets pasillo pasillo-sim pasillo-laser pasillo-filter pasillo-navigator \
    pasillo-gateway pasillo-viewer
fi
# The previous demo's recording: the recorder never overwrites a file.
rm -f "$out/flight.mcap"
status=0
if [[ $firmware == qemu ]]; then
  echo "flight demo: $(basename "$scenario" .yaml) seed $seed, navigator $method," \
    "firmware in qemu (mps2-an386, real time)"
  "$build/bin/pasillo" launch "$root/deploy/launch/flight_demo_qemu.yaml" \
    --arg scenario="$scenario" --arg seed="$seed" --arg method="$method" --arg out="$out" \
    --arg images="$build/firmware-m4" >"$out/launch.log" 2>&1 || status=$?
elif [[ $standalone == 1 ]]; then
  if [[ $method != nd ]]; then
    echo "demo.sh: --standalone flies the method of deploy/config/navigator.yaml" >&2
    exit 2
  fi
  echo "flight demo: $(basename "$scenario" .yaml) seed $seed, firmware standalone (real time)"
  "$build/bin/pasillo" launch "$root/deploy/launch/flight_demo_standalone.yaml" \
    --arg scenario="$scenario" --arg seed="$seed" --arg out="$out" \
    >"$out/launch.log" 2>&1 || status=$?
else
  echo "flight demo: $(basename "$scenario" .yaml) seed $seed, navigator $method (real time)"
  "$build/bin/pasillo" launch "$root/deploy/launch/flight_demo.yaml" \
    --arg scenario="$scenario" --arg seed="$seed" --arg method="$method" --arg out="$out" \
    >"$out/launch.log" 2>&1 || status=$?
fi

summary=$(grep -o 'summary outcome=.*' "$out/launch.log" | grep -v frames= | tail -n 1 || true)
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<" $summary"; }
if [[ -z "$summary" ]]; then
  echo "flight demo: no flight summary (launch exit $status); see $out/launch.log" >&2
  tail -n 20 "$out/launch.log" >&2
  exit 1
fi
echo "outcome:        $(field outcome) (success $(field success), launch exit $status)"
echo "distance flown: $(field distance_m) m"
echo "flight time:    $(field time_s) s (real-time factor $(field realtime_factor))"
echo "min clearance:  $(field min_clearance_m) m (centre to the nearest surface)"
echo "collisions:     $(field collisions)"
if [[ $firmware == qemu ]]; then
  echo "firmware log:   $out/firmware_debug.log (pulse reports on the image's clock)"
else
  echo "video:          $out/flight.avi"
  echo "snapshot:       $out/flight.png"
fi
echo "trajectory:     $out/trajectory.csv"
[[ $standalone == 1 || $firmware == qemu ]] ||
  echo "recording:      $out/flight.mcap (pasillo play, Foxglove, ros2 bag)"
echo "launch log:     $out/launch.log"
exit "$status"
