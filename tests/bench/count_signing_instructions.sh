#!/usr/bin/env bash
# Counts the x86-64 instructions per message of the firmware's link work under
# callgrind (tests/bench/signing_instructions.cpp): decode + verify of a signed
# YawSetpoint (genuine, and forged), decode of an unsigned one (the cost
# before signing), signing of a FirmwareTelemetry. Usage:
#   tests/bench/count_signing_instructions.sh BINARY [VERIFY_BUDGET]
# Prints the figures; with VERIFY_BUDGET, fails when decode + verify exceeds it.
set -euo pipefail
binary=$1
budget=${2:-}
n=1000
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
count() {  # mode function expected_accepted -> instructions per message
  local mode=$1 fn=$2 expected=$3
  valgrind --tool=callgrind --callgrind-out-file="$out/$mode.out" --toggle-collect="$fn" \
    "$binary" "$mode" "$n" >"$out/$mode.stdout" 2>"$out/$mode.stderr" || {
    cat "$out/$mode.stderr" >&2; exit 1; }
  local accepted total
  accepted=$(awk '/^messages/ {print $4}' "$out/$mode.stdout")
  total=$(awk '/^summary:/ {print $2}' "$out/$mode.out")
  [ -n "$total" ] && [ "$accepted" = "$expected" ] || {
    echo "$mode: no count or wrong result ($(cat "$out/$mode.stdout"))" >&2; exit 1; }
  echo $((total / n))
}
verify=$(count verify pasillo_link_message $n)
forged=$(count forged pasillo_link_message 0)
plain=$(count unsigned pasillo_link_message $n)
sign=$(count sign pasillo_sign_message $n)
echo "instructions per message: decode + verify (signed YawSetpoint, 37 B) $verify," \
  "forged (rejected) $forged, decode only (unsigned, 22 B) $plain," \
  "sign (FirmwareTelemetry, 44 B) $sign; verification adds $((verify - plain))"
if [ -n "$budget" ] && [ "$verify" -gt "$budget" ]; then
  echo "decode + verify: $verify instructions per message, over the budget of $budget"
  exit 1
fi
