#!/usr/bin/env bash
# Installs every Debian package that pasillo's build, tests and demo need.
# Idempotent: packages already present are reported and skipped.
set -euo pipefail

packages=(
  # build
  build-essential cmake ninja-build pkg-config git
  # host libraries
  libeigen3-dev libcli11-dev nlohmann-json3-dev zlib1g-dev
  # the MCAP codec's chunk compression (components/common/mcap)
  libzstd-dev liblz4-dev
  # tests, fuzzing, benchmarks, instruction counts
  libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-14-dev
  clang-format valgrind ccache
  # the permissions-table mutation fuzzer (tests/security/fuzz_table.py)
  python3
  # ROS's own .msg and IDL parsers, to check the generated ROS 2 package (tests/tools/check_ros2_package.py)
  python3-rosidl
  # DDS components: Fast DDS 2.9, its IDL generator and tools, config, logs, ptys
  libfastrtps-dev fastddsgen fastdds-tools libyaml-cpp-dev libspdlog-dev socat
  # viewer: OpenCV; a virtual display, screenshots (xwd) and key presses for its window test
  libopencv-dev xvfb x11-apps xdotool
  # portable-core cross check (Cortex-M4 as a stand-in for a non-x86 target)
  gcc-arm-none-eabi binutils-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib
  # deployment: two-host test (network namespaces, veth, loss), unit checks, DDS Security material
  iproute2 nftables systemd openssl libssl-dev
  # chaos flights' dds_delay / dds_reorder without sch_netem: iptables' NFQUEUE target and a
  # userspace delayer on libnetfilter_queue (components/cli/chaos/packet_delayer.cpp)
  iptables libnetfilter-queue-dev
  # ARM targets: the firmware on an emulated Cortex-M4 (mps2-an386), the arm64 companion build run
  # under qemu-user, its sysroot made from Debian's arm64 packages, and the .deb packages
  qemu-system-arm qemu-user-static crossbuild-essential-arm64 mmdebstrap dpkg-dev fakeroot
)

missing=()
for p in "${packages[@]}"; do
  if dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    :
  else
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=sudo
else
  sudo_cmd=
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -q
$sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup: installed ${missing[*]}"
