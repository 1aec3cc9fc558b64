#!/usr/bin/env bash
# Checks the deployment files without running containers:
#   1. `docker-compose -f deploy/docker-compose.yml config -q` (compose schema, secrets files);
#   2. every YAML file under deploy/k8s/ parses (with python3-yaml; skipped when it is missing).
# Usage: compose_config_test.sh [REPO_ROOT]   (default: two directories above this script)
set -euo pipefail

root="${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}"
cd "$root"

failed=0

# docker-compose v1 (Debian's `docker-compose`); fall back to the v2 plugin if that is all there is.
if command -v docker-compose >/dev/null 2>&1; then
  compose=(docker-compose)
elif command -v docker >/dev/null 2>&1 && docker compose version >/dev/null 2>&1; then
  compose=(docker compose)
else
  echo "FAIL: neither docker-compose nor 'docker compose' is installed (bash deploy/install-deps.sh)" >&2
  exit 1
fi

if "${compose[@]}" -f deploy/docker-compose.yml config -q; then
  echo "ok: ${compose[*]} -f deploy/docker-compose.yml config -q"
else
  echo "FAIL: ${compose[*]} -f deploy/docker-compose.yml config -q" >&2
  failed=1
fi

# docker-compose v1 `config` does not check that a secret's file exists (only `up` does), so check
# every `file:` of the resolved config here (paths there are absolute).
secret_files=$("${compose[@]}" -f deploy/docker-compose.yml config 2>/dev/null |
  sed -n 's/^ *file: *//p')
if [ -z "$secret_files" ]; then
  echo "FAIL: no secret files found in the resolved compose config" >&2
  failed=1
fi
while IFS= read -r f; do
  [ -n "$f" ] || continue
  if [ -s "$f" ]; then
    echo "ok: secret file $f exists"
  else
    echo "FAIL: secret file $f is missing or empty" >&2
    failed=1
  fi
done <<<"$secret_files"

# The token files must load: `<role> <token>` lines (roles viewer|operator|worker, tokens of 16+
# characters), and the worker token must be one of the gateway's worker tokens.
tokens=deploy/secrets/tokens
worker_token=deploy/secrets/worker_token
if [ -f "$tokens" ] && [ -f "$worker_token" ]; then
  if awk 'BEGIN { bad = 0; n = 0 }
          /^[ \t]*(#|$)/ { next }
          { n++
            if (NF != 2 || $1 !~ /^(viewer|operator|worker)$/ || length($2) < 16) {
              print FILENAME ":" FNR ": expected <viewer|operator|worker> <token of 16+ chars>" > "/dev/stderr"
              bad = 1 } }
          END { if (n == 0) { print FILENAME ": no tokens" > "/dev/stderr"; bad = 1 }
                exit bad }' "$tokens"; then
    echo "ok: $tokens is well formed"
  else
    echo "FAIL: $tokens is malformed" >&2
    failed=1
  fi
  wt=$(tr -d ' \t\r\n' <"$worker_token")
  if [ -n "$wt" ] && awk -v t="$wt" '$1 == "worker" && $2 == t { found = 1 } END { exit !found }' "$tokens"; then
    echo "ok: $worker_token matches a worker token in $tokens"
  else
    echo "FAIL: $worker_token is empty or not a worker token in $tokens" >&2
    failed=1
  fi
fi

PY=/usr/bin/python3  # Debian's interpreter, where python3-yaml is installed
if "$PY" -c 'import yaml' >/dev/null 2>&1; then
  shopt -s nullglob
  files=(deploy/k8s/*.yaml deploy/k8s/*.yml)
  if [ ${#files[@]} -eq 0 ]; then
    echo "FAIL: no YAML files under deploy/k8s/" >&2
    failed=1
  fi
  for f in "${files[@]}"; do
    if "$PY" -c 'import yaml,sys; list(yaml.safe_load_all(open(sys.argv[1])))' "$f"; then
      echo "ok: $f parses"
    else
      echo "FAIL: $f does not parse" >&2
      failed=1
    fi
  done
else
  echo "skip: python3 yaml module not importable (apt-get install python3-yaml); k8s YAML not checked"
fi

if [ "$failed" -ne 0 ]; then
  echo "compose_config_test: FAILED" >&2
  exit 1
fi
echo "compose_config_test: passed"
