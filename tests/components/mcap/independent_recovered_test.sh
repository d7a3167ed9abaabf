#!/usr/bin/env bash
# The independent reader on recovered files: the sample recording cut at many
# offsets (each compression), recovered by mcap::recover(), then read by the
# MCAP project's TypeScript readers (indexed and stream, CRCs validated).
# Usage: independent_recovered_test.sh NPM_DIR MCAP_WRITE_RECOVERED OUT_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
npm_dir=$1
writer=$2
out=$3
"$here/install_mcap_core.sh" "$npm_dir"
rm -rf "$out"
mkdir -p "$out"
"$writer" "$out" 16
node "$here/read_recovered_with_mcap_core.mjs" "$npm_dir" "$out"
