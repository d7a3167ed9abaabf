#!/usr/bin/env bash
# The main job: builds pasillo and flies the ND navigator offline over the
# bundled real URG-04LX log, printing a readable summary.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${PASILLO_BUILD_DIR:-$root/build}
shared=${PASILLO_SHARED_DIR:-$root/../shared}

bash "$root/scripts/setup.sh" >/dev/null
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j "$(nproc)" --target pasillo >/dev/null
"$build/bin/pasillo" nav offline --method "${1:-nd}" "$shared/data/real/urg04lx-breezyslam/exp1.dat"
