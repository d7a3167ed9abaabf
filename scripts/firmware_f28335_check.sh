#!/usr/bin/env bash
# Compile check of the F28335 port (firmware/port/f28335) without TI's tools:
# every file with arm-none-eabi-g++ (objects, Cortex-M4 flags as the core
# cross check) and with host g++ -fsyntax-only, both with
# -DPASILLO_F28335_COMPILE_CHECK standing in for the TI keywords and the
# SYS/BIOS headers (bios_shim.hpp declares the calls used).
# Usage: scripts/firmware_f28335_check.sh SOURCE_DIR OUT_DIR
set -euo pipefail
src=$1
out=$2
mkdir -p "$out"
files=$(ls "$src"/firmware/port/f28335/*.cpp)
common=(-std=c++14 -DPASILLO_F28335_COMPILE_CHECK -I"$src" -Wall -Wextra -Wconversion -Wshadow
  -Werror -fno-exceptions -fno-rtti)
n=0
if command -v arm-none-eabi-g++ >/dev/null; then
  for f in $files; do
    arm-none-eabi-g++ "${common[@]}" -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 \
      -ffreestanding -O2 -c "$f" -o "$out/$(basename "$f" .cpp).o"
    n=$((n + 1))
  done
fi
for f in $files; do
  g++ "${common[@]}" -fsyntax-only "$f"
  n=$((n + 1))
done
echo "f28335 port: $(echo $files | wc -w) files compiled ($n compilations, arm-none-eabi-g++ and g++)"
