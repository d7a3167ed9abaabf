#!/usr/bin/env bash
# Builds the Cortex-M4 firmware images for qemu's mps2-an386 board
# (firmware/port/mps2_an386) with arm-none-eabi-g++ and newlib-nano (no
# syscalls, no heap: the link fails if malloc/new is pulled in): app + core
# at 682 readings, the port, its own start-up code and linker script.
#   OUT_DIR/firmware_m4_companion.elf, OUT_DIR/firmware_m4_standalone.elf
# and prints arm-none-eabi-size of each. Nothing is rebuilt when both images
# are newer than every source.
# Usage: scripts/firmware_m4.sh [SOURCE_DIR] [OUT_DIR]
set -euo pipefail
src=$(cd "${1:-$(dirname "$0")/..}" && pwd)
out=${2:-$src/build/firmware-m4}
mkdir -p "$out/obj"
out=$(cd "$out" && pwd)
port=$src/firmware/port/mps2_an386
images=("$out/firmware_m4_companion.elf" "$out/firmware_m4_standalone.elf")

up_to_date() {
  local img
  for img in "${images[@]}"; do
    [[ -f $img ]] || return 1
    [[ -z $(find "$src/core" "$src/firmware/app" "$src/firmware/hal" "$port" "$0" -newer "$img" \
      -type f -print -quit) ]] || return 1
  done
}

if ! up_to_date; then
  arch=(-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16)
  flags=("${arch[@]}" -std=c++14 -ffreestanding -fno-exceptions -fno-rtti -fno-threadsafe-statics
    -fno-use-cxa-atexit -fno-math-errno -O2 -ffunction-sections -fdata-sections -Wall -Wextra
    -Werror -DPASILLO_MAX_SCAN_READINGS=682 -I"$src")
  rm -f "$out"/obj/*.o
  ls "$src"/core/*/*.cpp "$src"/firmware/app/*.cpp "$port"/*.cpp | grep -v '/main\.cpp$' |
    xargs -P 2 -I{} sh -c 'o="$1/obj/$(echo "$2" | sed "s|^$3/||; s|/|_|g").o"
      arm-none-eabi-g++ $4 -c "$2" -o "$o"' _ "$out" {} "$src" "${flags[*]}"
  arm-none-eabi-ar rcs "$out/libfirmware.a" "$out"/obj/*.o
  for mode in companion standalone; do
    defs=()
    [[ $mode == standalone ]] && defs=(-DPASILLO_FIRMWARE_STANDALONE)
    arm-none-eabi-g++ "${flags[@]}" "${defs[@]}" -c "$port/main.cpp" -o "$out/main_$mode.o"
    # startup.o first: its vector table is the image's first word.
    arm-none-eabi-g++ "${arch[@]}" -nostartfiles --specs=nano.specs -T "$port/mps2_an386.ld" \
      -Wl,--gc-sections -Wl,-Map="$out/firmware_m4_$mode.map" \
      "$out/obj/firmware_port_mps2_an386_startup.cpp.o" "$out/main_$mode.o" "$out/libfirmware.a" \
      -lm -o "$out/firmware_m4_$mode.elf"
  done
fi
arm-none-eabi-size "${images[@]}"
