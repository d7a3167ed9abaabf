#!/usr/bin/env bash
# The free-command share is one figure: `pasillo nav offline` and nd_vs_mrpt
# count the same free and counted scans on a log (both use core/eval).
# Usage: same_share.sh PASILLO_CLI ND_VS_MRPT LOG
set -euo pipefail
cli=$1
bench=$2
log=$3
offline=$("$cli" nav offline "$log" | sed -n 's/^  free commands .*(\([0-9]*\) of \([0-9]*\) scans.*/\1 \2/p')
side=$("$bench" --passes 1 "$log" | sed -n 's/^[a-z0-9]*: counted \([0-9]*\) of .*free ND \([0-9]*\),.*/\2 \1/p')
echo "nav offline: free counted = $offline; nd_vs_mrpt: $side"
[ -n "$offline" ] && [ "$offline" = "$side" ]
