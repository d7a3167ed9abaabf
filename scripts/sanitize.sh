#!/usr/bin/env bash
# Builds the unit and tool tests with AddressSanitizer + UndefinedBehaviorSanitizer
# (-DPASILLO_SANITIZE=ON) in their own tree and runs them; any report fails.
# Usage: scripts/sanitize.sh BUILD_DIR
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/build/sanitize}
cmake -S "$root" -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPASILLO_SANITIZE=ON \
  -DPASILLO_BUILD_BENCHMARKS=OFF >/dev/null
tests=(test_scip test_nav test_scan_log test_cli test_scip_session test_urg_emulator test_testkit test_link
  test_firmware_pwm test_firmware_failsafe test_firmware_link test_firmware_app_companion
  test_firmware_app_standalone test_xbee_radio test_mcap_records test_mcap_codec)
cmake --build "$out" -j 2 --target "${tests[@]}" pasillo pasillo-urg-emulator >/dev/null
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${tests[@]}"; do
  bin=$(find "$out/tests" -name "$t" -type f -executable | head -n 1)
  echo "sanitize: $t"
  "$bin" --gtest_brief=1
done
echo "sanitize: ${#tests[@]} test binaries clean under ASan + UBSan"
