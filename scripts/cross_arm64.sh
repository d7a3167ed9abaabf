#!/usr/bin/env bash
# The arm64 companion-board build (docs/ARM64.md): an arm64 sysroot made from
# Debian 12's own arm64 packages in out/sysroot-arm64 (mmdebstrap, the host's
# packages untouched), then a cross build with Debian's aarch64-linux-gnu-g++
# in out/build-arm64 and, with --test, its tests under qemu-user.
# Idempotent: a sysroot of the same package list is kept, the build is incremental.
#   scripts/cross_arm64.sh [--sysroot-only] [--targets "T..."] [--test [CTEST ARGS...]] [-j N]
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
sysroot="${PASILLO_ARM64_SYSROOT:-$root/out/sysroot-arm64}"
build_dir="${PASILLO_ARM64_BUILD_DIR:-$root/out/build-arm64}"
mirror="${PASILLO_DEBIAN_MIRROR:-http://deb.debian.org/debian}"
jobs=1
sysroot_only=0
run_tests=0
targets="pasillo_companion pasillo_qemu_socket_shim"
targets_given=0
ctest_args=(--timeout 900)
while [ $# -gt 0 ]; do
  case "$1" in
    --sysroot-only) sysroot_only=1 ;;
    --targets) targets="$2"; targets_given=1; shift ;;
    -j) jobs="$2"; shift ;;
    --test) run_tests=1; shift; ctest_args+=("$@"); break ;;
    *) echo "cross_arm64: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
# --test alone builds what it runs.
if [ "$run_tests" -eq 1 ] && [ "$targets_given" -eq 0 ]; then
  targets="$targets pasillo_core_tests pasillo_component_tests"
fi

# Debian 12 arm64 packages of the sysroot: the C/C++ runtime and every library
# the companion programs and their tests link (their dependencies come along).
packages=(
  libc6-dev libstdc++-12-dev libgcc-12-dev
  libfastrtps-dev libfastcdr-dev libyaml-cpp-dev libspdlog-dev libfmt-dev
  libcli11-dev nlohmann-json3-dev libeigen3-dev zlib1g-dev libzstd-dev liblz4-dev
  libgtest-dev libgmock-dev libnetfilter-queue-dev libssl-dev
)

# Absolute symlinks inside the sysroot (libfoo.so -> /lib/...) made relative,
# so the cross linker resolves them inside it, not on the host.
relative_symlinks() {
  local dir="$1" link target
  find "$dir" -type l -lname '/*' -print0 | while IFS= read -r -d '' link; do
    target="$(readlink "$link")"
    ln -sfn "$(realpath -m --relative-to="$(dirname "$link")" "$dir$target")" "$link"
  done
}

# Debian's Fast DDS CMake packages name their files as /usr/...: made relative to the
# sysroot that CMake is given (CMAKE_SYSROOT of cmake/toolchains/aarch64-linux-gnu.cmake).
sysroot_cmake_configs() {
  grep -rlE 'set\(_IMPORT_PREFIX "/usr"\)|"/usr/lib/aarch64-linux-gnu/lib' "$1/usr/lib/aarch64-linux-gnu/cmake" |
    xargs -r sed -i -e 's|set(_IMPORT_PREFIX "/usr")|set(_IMPORT_PREFIX "${CMAKE_SYSROOT}/usr")|' \
      -e 's|"/usr/lib/aarch64-linux-gnu/lib|"${CMAKE_SYSROOT}/usr/lib/aarch64-linux-gnu/lib|g'
}

# qemu-aarch64 -L reads an absolute path from the sysroot whenever it exists there:
# no device nodes, temporary folders or host files in it, so that /dev/shm, /dev/pts,
# /tmp, /etc/resolv.conf and /etc/hostname stay the host's for the emulated programs.
sysroot_host_paths() {
  rm -rf "$1/dev" "$1/tmp" "$1/run" "$1/etc/resolv.conf" "$1/etc/hostname"
}

make_sysroot() {
  local stamp="$sysroot/.pasillo-sysroot" want
  want="bookworm arm64 recipe 3 ${packages[*]}"
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
    echo "cross_arm64: sysroot $sysroot is up to date"
    return
  fi
  echo "cross_arm64: making the arm64 sysroot in $sysroot"
  rm -rf "$sysroot.tmp"
  mkdir -p "$(dirname "$sysroot")"
  # extract: the packages and their dependencies unpacked, no maintainer scripts run.
  local include
  include="$(IFS=,; echo "${packages[*]}")"
  mmdebstrap --variant=extract --architectures=arm64 --include="$include" \
    --skip=cleanup/apt/lists bookworm "$sysroot.tmp" "$mirror" \
    "deb $mirror bookworm-updates main" "deb http://deb.debian.org/debian-security bookworm-security main"
  relative_symlinks "$sysroot.tmp"
  sysroot_cmake_configs "$sysroot.tmp"
  sysroot_host_paths "$sysroot.tmp"
  rm -rf "$sysroot"
  mv "$sysroot.tmp" "$sysroot"
  echo "$want" >"$stamp"
}

make_sysroot
[ "$sysroot_only" -eq 1 ] && exit 0

# Configure once (again when the toolchain file changes): no viewer, no benchmarks. The
# toolchain's flags (-ffp-contract=off) only reach a fresh cache: an older one is dropped.
if [ -f "$build_dir/CMakeCache.txt" ] && ! grep -q 'CMAKE_CXX_FLAGS:.*-ffp-contract=off' "$build_dir/CMakeCache.txt"; then
  rm -f "$build_dir/CMakeCache.txt"
fi
if [ ! -f "$build_dir/CMakeCache.txt" ] || [ "$root/cmake/toolchains/aarch64-linux-gnu.cmake" -nt "$build_dir/build.ninja" ]; then
  cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/aarch64-linux-gnu.cmake" \
    -DPASILLO_ARM64_SYSROOT="$sysroot" -DPASILLO_BUILD_VIEWER=OFF -DPASILLO_BUILD_BENCHMARKS=OFF
fi
# shellcheck disable=SC2086  # targets is a list
cmake --build "$build_dir" -j "$jobs" --target $targets

# The tests of the core and the components, each arm64 binary under qemu-aarch64.
if [ "$run_tests" -eq 1 ]; then
  for dir in "$build_dir"/tests/kit "$build_dir"/tests/core/* "$build_dir"/tests/components/*; do
    [ -f "$dir/CTestTestfile.cmake" ] || continue
    ctest --test-dir "$dir" --output-on-failure "${ctest_args[@]}" || status=$?
  done
  exit "${status:-0}"
fi
