#!/usr/bin/env bash
# The arm64 step that fits CI (docs/ARM64.md): the sysroot, the cross build of the
# core tests and the chain's three programs, the core tests under qemu-aarch64, and
# test_chain_arm64 (those programs on loopback DDS with this machine's URG emulator
# and participant) from the host build. The whole cross build and its component tests
# are `scripts/cross_arm64.sh --test`, a documented command, not CI.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
host_build="${PASILLO_BUILD_DIR:-$root/build}"
arm64_build="${PASILLO_ARM64_BUILD_DIR:-$root/out/build-arm64}"
jobs="${PASILLO_JOBS:-$(nproc)}"

seconds() { date +%s; }
t0=$(seconds)
"$root/scripts/cross_arm64.sh" -j "$jobs" \
  --targets "pasillo_core_tests pasillo-laser pasillo-filter pasillo-navigator pasillo_qemu_socket_shim"
t1=$(seconds)
for dir in "$arm64_build"/tests/core/*; do
  [ -f "$dir/CTestTestfile.cmake" ] || continue
  ctest --test-dir "$dir" --output-on-failure -j "$jobs" --timeout 600
done
t2=$(seconds)

# The interop test lives in the host build, pointed at the arm64 programs.
cmake -S "$root" -B "$host_build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPASILLO_ARM64_BIN_DIR="$arm64_build/bin"
cmake --build "$host_build" -j "$jobs" --target test_chain_arm64
ctest --test-dir "$host_build" -R '^Arm64Chain\.' --output-on-failure --timeout 600
t3=$(seconds)
echo "ci_arm64: sysroot + cross build $((t1 - t0)) s, core tests under qemu $((t2 - t1)) s," \
  "interop test $((t3 - t2)) s"
