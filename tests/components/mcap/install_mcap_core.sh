#!/usr/bin/env bash
# Installs the MCAP project's TypeScript library (@mcap/core and its zstd/lz4
# decompressors, the versions of npm/package-lock.json) into NPM_DIR with
# `npm ci`; nothing is downloaded when NPM_DIR already holds that lock file.
# Exit 77 (CTest's skip) with npm's own output when the registry is not reachable.
# Usage: install_mcap_core.sh NPM_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
npm_dir=$1
mkdir -p "$npm_dir"
if cmp -s "$here/npm/package-lock.json" "$npm_dir/package-lock.json" &&
    [ -d "$npm_dir/node_modules/@mcap/core" ]; then
  exit 0
fi
cp "$here/npm/package.json" "$here/npm/package-lock.json" "$npm_dir/"
if ! npm ci --prefix "$npm_dir" --no-audit --no-fund --prefer-offline >"$npm_dir/install.log" 2>&1; then
  cat "$npm_dir/install.log"
  echo "install_mcap_core: npm ci into $npm_dir failed (output above)"
  exit 77
fi
echo "install_mcap_core: $(cd "$npm_dir" && npm ls --depth=0 2>/dev/null | tail -n +2 | tr -d '\n')"
