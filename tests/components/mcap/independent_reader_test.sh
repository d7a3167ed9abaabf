#!/usr/bin/env bash
# The independent reader test: our writer's sample files (each compression) read
# by the MCAP project's own TypeScript reader (McapIndexedReader and
# McapStreamReader, CRCs validated), checked against the writer's manifest.
# Usage: independent_reader_test.sh NPM_DIR MCAP_WRITE_SAMPLES OUT_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
npm_dir=$1
writer=$2
out=$3
"$here/install_mcap_core.sh" "$npm_dir"
mkdir -p "$out"
"$writer" "$out"
node "$here/read_with_mcap_core.mjs" "$npm_dir" "$out"
