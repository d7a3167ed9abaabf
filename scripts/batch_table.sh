#!/usr/bin/env bash
# Flies every scenario family with every method (ND and the potential field
# also on the firmware app) and prints docs/SIMULATION.md's two results tables
# (success by family and method; collisions, clearance, time, centring, speed).
# Usage: scripts/batch_table.sh [PASILLO_BINARY] [RUNS] [FIRST_SEED]
set -euo pipefail

pasillo=${1:-build/bin/pasillo}
runs=${2:-200}
seed=${3:-1}
families=(gallery gap two_obstacles door t_junction cross l_corner pipe dead_end)
columns=("nd pipeline" "nd firmware" "potential pipeline" "potential firmware" "axis pipeline")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

field() {  # field NAME FILE: a number (or null) from the batch's one-object JSON
  grep -o "\"$1\": *[^,}]*" "$2" | head -1 | sed 's/.*: *//'
}

for f in "${families[@]}"; do
  for c in "${columns[@]}"; do
    read -r method navigator <<<"$c"
    "$pasillo" sim batch --family "$f" --method "$method" --navigator "$navigator" \
      --runs "$runs" --seed "$seed" --format json >"$out/$f.$method.$navigator.json"
  done
done

echo "| family | ND | ND, firmware app | potential | potential, firmware app | axis |"
echo "| --- | --- | --- | --- | --- | --- |"
for f in "${families[@]}"; do
  row="| \`$f\` |"
  for c in "${columns[@]}"; do
    read -r method navigator <<<"$c"
    j="$out/$f.$method.$navigator.json"
    s=$(field successes "$j")
    cell=$(awk -v s="$s" -v n="$runs" 'BEGIN { printf "%.1f %% (%d/%d)", 100 * s / n, s, n }')
    [ "$f" = dead_end ] && cell="$cell, blocked $(field blocked_reported "$j")"
    row="$row $cell |"
  done
  echo "$row"
done

echo
echo "| family, method | collisions | timeouts | min clearance [m] | mean time [s] | RMS centring [m] | sim s / wall s |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
for f in "${families[@]}"; do
  for c in "${columns[@]}"; do
    read -r method navigator <<<"$c"
    j="$out/$f.$method.$navigator.json"
    name="$f, $method"
    [ "$navigator" = firmware ] && name="$name, firmware"
    awk -v name="$name" -v col="$(field collisions "$j")" -v to="$(field timeouts "$j")" \
      -v clr="$(field min_clearance_m "$j")" -v t="$(field mean_time_s "$j")" \
      -v rms="$(field rms_centering_m "$j")" -v speed="$(field sim_s_per_wall_s "$j")" \
      'BEGIN { printf "| %s | %d | %d | %.3f | %.1f | %s | %.0f |\n", name, col, to, clr, t,
               (rms == "null" ? "-" : sprintf("%.3f", rms)), speed }'
  done
done
