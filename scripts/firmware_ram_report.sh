#!/usr/bin/env bash
# Static RAM report of the firmware: builds app + core for a Cortex-M4
# (freestanding, no exceptions, no RTTI) with a stub HAL and main
# (firmware/port/bare), links it with newlib (nosys), prints
# arm-none-eabi-size text/data/bss and fails when data+bss >= the budget
# (default 32 KiB) or when heap, new/delete, __cxa_*, unwinder or stdio
# symbols appear.
#
# core's scan capacity (kMaxScanReadings, 2880 for every laser of the host
# components) sizes the ND workspace (~61 KB); the firmware needs 682
# (URG-04LX steps 44..725). If core/common/scan.hpp honours
# -DPASILLO_MAX_SCAN_READINGS the script uses it, otherwise it compiles a
# copy of core with the constant set to 682 (the working tree is not touched).
#
# Usage: scripts/firmware_ram_report.sh SOURCE_DIR OUT_DIR [BUDGET_BYTES]
set -euo pipefail
src=$1
out=$2
budget=${3:-32768}
readings=682
rm -rf "$out"
mkdir -p "$out/obj" "$out/src"
flags=(-std=c++14 -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -ffreestanding
  -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit -fno-math-errno -O2
  -ffunction-sections -fdata-sections -fstack-usage -Wall -Wextra -Werror)
if grep -q PASILLO_MAX_SCAN_READINGS "$src/core/common/scan.hpp"; then
  cp -r "$src/core" "$out/src/core"
  flags+=(-DPASILLO_MAX_SCAN_READINGS=$readings)
  how="-DPASILLO_MAX_SCAN_READINGS=$readings"
else
  cp -r "$src/core" "$out/src/core"
  sed -i "s/constexpr size_t kMaxScanReadings = [0-9]*;/constexpr size_t kMaxScanReadings = $readings;/" \
    "$out/src/core/common/scan.hpp"
  grep -q "kMaxScanReadings = $readings;" "$out/src/core/common/scan.hpp" || {
    echo "cannot set kMaxScanReadings in the copy of core/common/scan.hpp"; exit 1; }
  how="a copy of core with kMaxScanReadings = $readings"
fi
mkdir -p "$out/src/firmware"
cp -r "$src/firmware/app" "$src/firmware/hal" "$src/firmware/port" "$out/src/firmware/"
sources=$(ls "$out"/src/core/*/*.cpp "$out"/src/firmware/app/*.cpp)
for f in $sources; do echo "$f"; done | xargs -P 2 -I{} sh -c \
  'o="'"$out"'/obj/$(echo {} | sed "s|.*/src/||; s|/|_|g").o"; arm-none-eabi-g++ '"${flags[*]}"' -I'"$out"'/src -c {} -o "$o"'
arm-none-eabi-ar rcs "$out/libfirmware.a" "$out"/obj/*.o
arm-none-eabi-g++ "${flags[@]}" -I"$out/src" -c "$out/src/firmware/port/bare/ram_image_main.cpp" \
  -o "$out/main.o"
arch=(-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16)
if [[ "$(arm-none-eabi-g++ "${arch[@]}" -print-file-name=libc.a)" == /* ]]; then
  runtime="newlib-nano (nosys)"
  arm-none-eabi-g++ "${arch[@]}" --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections -Wl,-Map="$out/firmware.map" \
    "$out/main.o" "$out/libfirmware.a" -lm -o "$out/firmware.elf"
else
  # No C library in this toolchain: memcpy/memset and libm traps from firmware/port/bare.
  runtime="no C library: firmware/port/bare/freestanding_runtime.cpp, text without libm"
  arm-none-eabi-g++ "${flags[@]}" -c "$out/src/firmware/port/bare/freestanding_runtime.cpp" \
    -o "$out/runtime.o"
  arm-none-eabi-g++ "${arch[@]}" -nostdlib -Wl,--gc-sections -Wl,-Map="$out/firmware.map" \
    -Wl,-e,_start "$out/main.o" "$out/runtime.o" "$out/libfirmware.a" -lgcc -o "$out/firmware.elf"
fi

# Forbidden references from app + core (before linking), and forbidden code in the image.
undefined=$(arm-none-eabi-nm -u "$out/libfirmware.a" | awk 'NF==2 {print $2}' | sort -u)
defined_lib=$(arm-none-eabi-nm --defined-only "$out/libfirmware.a" | awk 'NF==3 {print $3}' | sort -u)
external=$(comm -23 <(echo "$undefined") <(echo "$defined_lib"))
forbidden='^(malloc|calloc|realloc|free|_malloc_r|_free_r|_Znw.*|_Zna.*|_Zdl.*|_Zda.*|__cxa_.*|__gxx_personality.*|_Unwind_.*|__aeabi_unwind.*|__dynamic_cast|printf|fprintf|sprintf|snprintf|vsnprintf|vfprintf|puts|putchar|fputs|fwrite|fopen|fclose|fflush|_impure_ptr|stdout|stderr|abort|exit|atexit)$'
bad_refs=$(echo "$external" | grep -E "$forbidden" || true)
image_syms=$(arm-none-eabi-nm --defined-only "$out/firmware.elf" | awk 'NF==3 {print $3}' | sort -u)
image_forbidden='^(malloc|calloc|realloc|_malloc_r|_Znw.*|_Zna.*|_Zdl.*|_Zda.*|__cxa_throw|__cxa_allocate_exception|__cxa_begin_catch|__gxx_personality.*|_Unwind_.*|__dynamic_cast|printf|fprintf|sprintf|snprintf|vfprintf|_vfprintf_r|puts|fputs|fwrite|fopen)$'
bad_image=$(echo "$image_syms" | grep -E "$image_forbidden" || true)

read -r text data bss < <(arm-none-eabi-size "$out/firmware.elf" | awk 'NR==2 {print $1, $2, $3}')
ram=$((data + bss))
echo "firmware image (app + core, Cortex-M4, $how; runtime: $runtime): text $text B, data $data B, bss $bss B"
echo "static RAM (data+bss): $ram B = $(awk "BEGIN {printf \"%.1f\", $ram/1024}") KiB of a $budget B budget (F28335 SARAM: 68 KiB)"
echo "largest static objects:"
arm-none-eabi-nm --size-sort -S -t d -C "$out/firmware.elf" | awk '$3 ~ /^[bBdD]$/' | tail -8 |
  awk '{name = $4; for (i = 5; i <= NF; ++i) name = name " " $i; printf "  %6d B  %s\n", $2, name}'
echo "largest stack frames (-fstack-usage, per function, not call depth):"
cat "$out"/obj/*.su 2>/dev/null | sort -t$'\t' -k2 -n | tail -5 |
  awk -F'\t' '{f = $1; sub(/^[^:]*:[0-9]+:[0-9]+:/, "", f); printf "  %6d B  %s\n", $2, f}'
echo "external references of app + core: $(echo $external)"
status=0
if [ -n "$bad_refs" ]; then
  echo "FORBIDDEN references in app + core: $(echo $bad_refs)"
  status=1
fi
if [ -n "$bad_image" ]; then
  echo "FORBIDDEN code linked into the image: $(echo $bad_image)"
  status=1
fi
if [ "$ram" -ge "$budget" ]; then
  echo "static RAM $ram B is not below the budget of $budget B"
  status=1
fi
[ $status -eq 0 ] && echo "ok: below budget, no heap, exceptions, RTTI, unwinder or stdio"
exit $status
