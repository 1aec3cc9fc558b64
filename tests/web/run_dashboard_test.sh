#!/usr/bin/env bash
# ctest dashboard.browser: the dashboard in headless Chromium. Fails, saying what is missing,
# without node, Chromium or the npm dependencies (deploy/install-deps.sh installs the first two,
# the dashboard.npm_ci fixture the last).
set -euo pipefail
bin="$1" deps="$2" out="$3"
chromium="${CHROMIUM:-/usr/bin/chromium}"
fail() { echo "dashboard browser test: $*" >&2; exit 1; }
command -v node >/dev/null 2>&1 || fail "node is not installed (bash deploy/install-deps.sh)"
[[ -x "$chromium" ]] || fail "no Chromium at $chromium (bash deploy/install-deps.sh, or set CHROMIUM)"
[[ -d "$deps/node_modules/playwright-core" ]] ||
  fail "playwright-core is not installed in $deps (run ctest -R dashboard.npm_ci)"
SCANFORGE_BIN="$bin" NODE_DEPS="$deps" OUT="$out" CHROMIUM="$chromium" \
  exec node "$(dirname "$0")/dashboard_test.mjs"
