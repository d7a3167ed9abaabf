#!/usr/bin/env bash
# Shows that the mps2-an386 linker script refuses a heap: links the
# companion image once more with an object that calls malloc and once with
# one that calls operator new, and passes only when both links fail with the
# script's message. Needs scripts/firmware_m4.sh's OUT_DIR (its objects).
# Usage: scripts/firmware_m4_no_heap_check.sh SOURCE_DIR OUT_DIR
set -euo pipefail
src=$(cd "$1" && pwd)
out=$(cd "$2" && pwd)
port=$src/firmware/port/mps2_an386
arch=(-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '#include <stdlib.h>\nextern "C" void* pasillo_heap_user() { return malloc(16); }\n' >"$tmp/malloc.cpp"
printf 'void* pasillo_heap_user_new() { return new int(1); }\n' >"$tmp/new.cpp"
status=0
for user in malloc new; do
  arm-none-eabi-g++ "${arch[@]}" -std=c++14 -fno-exceptions -fno-rtti -O2 -c "$tmp/$user.cpp" \
    -o "$tmp/$user.o"
  # --undefined keeps the user (and what it calls) in the image despite --gc-sections.
  sym=$(arm-none-eabi-nm "$tmp/$user.o" | awk '$2 == "T" {print $3; exit}')
  if arm-none-eabi-g++ "${arch[@]}" -nostartfiles --specs=nano.specs -T "$port/mps2_an386.ld" \
    -Wl,--gc-sections -Wl,--undefined="$sym" "$out/obj/firmware_port_mps2_an386_startup.cpp.o" \
    "$out/main_companion.o" "$tmp/$user.o" "$out/libfirmware.a" -lm -o "$tmp/image.elf" \
    >"$tmp/link.log" 2>&1; then
    echo "FAIL: an image with $user linked"
    status=1
  elif grep -q "no heap" "$tmp/link.log"; then
    echo "ok: $user refused: $(grep -o 'no heap[^"]*' "$tmp/link.log" | head -n 1)"
  else
    echo "FAIL: the $user link failed for another reason:"
    cat "$tmp/link.log"
    status=1
  fi
done
exit $status
