#!/usr/bin/env bash
# Runs scanforge's benchmarks and prints their figures: `make bench`, or
#   bash bench/run.sh BUILD_DIR [extra jobs_bench flags...]
# Extra flags are passed on, e.g. `bash bench/run.sh build --jobs=5000 --scenarios=latency`.
set -euo pipefail

BUILD_DIR="${1:-build}"
shift || true
BENCH="${BUILD_DIR}/bench/jobs_bench"
if [[ ! -x "${BENCH}" ]]; then
  echo "run.sh: ${BENCH} not found; build it first: cmake --build ${BUILD_DIR} --target jobs_bench" >&2
  exit 1
fi

echo "== machine: $(nproc) cores, $(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -1)"
echo "== jobs_bench (see bench/README.md for what each line measures)"
"${BENCH}" \
  --jobs=20000 --workers=4 --submitters=2 \
  --with_fsync --sync_jobs=2000 \
  --heartbeats=200 --history=100000 --cycles=1000 \
  "$@"
