#!/usr/bin/env bash
# Installs the benchmark-only peer: MRPT's reactive navigation (CHolonomicND), for the side-by-side
# ND benchmark (tests/bench/mrpt). Not needed to build, test or fly pasillo. Idempotent.
set -euo pipefail
packages=(libmrpt-nav-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup_bench: all ${#packages[@]} packages already installed"
  exit 0
fi
sudo_cmd=
[ "$(id -u)" -eq 0 ] || sudo_cmd=sudo
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -q
$sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup_bench: installed ${missing[*]}"
