#!/usr/bin/env bash
# Runs scanforge's benchmarks and prints their figures: `make bench`, or
#   bash bench/run.sh BUILD_DIR [extra jobs_bench flags...]
# Extra flags are passed on, e.g. `bash bench/run.sh build --jobs=5000 --scenarios=latency`.
# Then the ground benchmarks (bench/ground/README.md: throughput, memory, quality, PMF) and the
# gap-filling comparison with SAGA (bench/gap_fill/README.md) and the scan planner
# (bench/scanplan/README.md); BENCH_ONLY=jobs|ground|gap_fill|scanplan runs one of them.
set -euo pipefail

BUILD_DIR="${1:-build}"
shift || true
BENCH="${BUILD_DIR}/bench/jobs_bench"
if [[ ! -x "${BENCH}" ]]; then
  echo "run.sh: ${BENCH} not found; build it first: cmake --build ${BUILD_DIR} --target jobs_bench" >&2
  exit 1
fi

echo "== machine: $(nproc) cores, $(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -1)"
only="${BENCH_ONLY:-}"
if [[ -z "$only" || "$only" == jobs ]]; then
echo "== jobs_bench (see bench/README.md for what each line measures)"
"${BENCH}" \
  --jobs=20000 --workers=4 --submitters=2 \
  --with_fsync --sync_jobs=2000 \
  --heartbeats=200 --history=100000 --cycles=1000 \
  "$@"
fi
if [[ -z "$only" || "$only" == ground ]]; then
  echo "== ground_bench (bench/ground/README.md)"
  "${BUILD_DIR}/bench/ground/ground_bench" --scenes='10M;100M'
  "${BUILD_DIR}/bench/ground/ground_bench" --scenes='scans8;scans15;scans24;scans48'
  echo "== the whole ground job's memory (bench/ground/job_memory.sh)"
  bash bench/ground/job_memory.sh "${BUILD_DIR}"
  echo "== pmf_compare (bench/ground/README.md)"
  "${BUILD_DIR}/bench/ground/pmf_compare" --exact_voxels_mm=200,100,50 --timeout_s=120
fi
if [[ -z "$only" || "$only" == gap_fill ]]; then
  echo "== gap filling vs SAGA (bench/gap_fill/README.md)"
  bash bench/gap_fill/run_saga_compare.sh "${BUILD_DIR}"
fi
if [[ -z "$only" || "$only" == scanplan ]]; then
  echo "== scanplan_bench (bench/scanplan/README.md)"
  "${BUILD_DIR}/bench/scanplan/scanplan_bench" --areas=25000,67500 --lines=50,100
fi
