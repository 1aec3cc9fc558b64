#!/usr/bin/env bash
# ctest fixture dashboard.npm_ci: installs the browser test's npm dependencies (package.json and
# its lockfile, never copied into the repo) into the build tree, once per lockfile.
set -euo pipefail
src="$(dirname "$0")" deps="$1"
command -v npm >/dev/null 2>&1 || { echo "npm is not installed (bash deploy/install-deps.sh)" >&2; exit 1; }
mkdir -p "$deps"
if [[ -d "$deps/node_modules/playwright-core" ]] && cmp -s "$src/package-lock.json" "$deps/package-lock.json"; then
  exit 0
fi
cp "$src/package.json" "$src/package-lock.json" "$deps/"
npm ci --prefix "$deps" --no-audit --no-fund
