#!/usr/bin/env bash
# Peak memory and time of the whole ground job (`scanforge ground --survey`: segmentation,
# classification into LAS + E57, tiled gap filling, deviation map, regions, flatness over the
# floor, PNGs) on simulated halls that grow with the stations at 49 m² a station.
#   bash bench/ground/job_memory.sh BUILD_DIR [HALLS]   HALLS default "28x14 42x28 56x42 84x56"
# Each hall is simulated at 2.5 mrad (STEP_MRAD) with a 7 m station grid, ingested offline into its
# own data directory, then the job runs under /usr/bin/time with CACHE_MIB (default 128) MiB for the
# candidates; the store and outputs are removed afterwards. 84x56 (95 stations, 250 M points) needs
# ~9 GB of free disk for its E57 and store.
set -euo pipefail

cli="${1:-build}/tools/cli/scanforge"
halls="${2:-28x14 42x28 56x42 84x56}"
cache_mib="${CACHE_MIB:-128}"
[[ -x "$cli" ]] || { echo "job_memory: no $cli; build it first" >&2; exit 1; }
work="$(mktemp -d "${TMPDIR:-/tmp}/scanforge-job-memory.XXXXXX")"
trap '[[ -n "${KEEP:-}" ]] || rm -rf "$work"' EXIT

printf '%-8s %6s %12s %11s %9s %8s %9s %8s %11s\n' hall scans points candidates ingest_s job_s s/scan peak_MiB grid_cells
for hall in $halls; do
  dir="$work/$hall"
  "$cli" simulate --out="$dir/sim" --hall="$hall" --station_spacing=7 --step_mrad="${STEP_MRAD:-2.5}" \
    --format=e57 >"$dir.simulate.log" 2>&1
  start=$(date +%s.%N)
  "$cli" ingest "$dir/sim/points.e57" --data_dir="$dir/data" >"$dir.ingest.log" 2>&1
  ingest_s=$(echo "$(date +%s.%N) - $start" | bc)
  rm -rf "$dir/sim"
  survey=$(tail -1 "$dir.ingest.log")
  /usr/bin/time -v "$cli" ground --survey="$survey" --data_dir="$dir/data" --out="$dir/out" \
    --flatness=din18202-row3 --cache_mib="$cache_mib" >"$dir.ground.log" 2>"$dir.time.log"
  peak_kib=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$dir.time.log")
  python3 - "$dir/out/ground.json" "$hall" "$ingest_s" "$peak_kib" <<'PY'
import json, sys
report, hall, ingest_s, peak_kib = json.load(open(sys.argv[1])), sys.argv[2], float(sys.argv[3]), int(sys.argv[4])
scans = len(report["virtual_points"])
candidates = next(p["points_out"] for p in report["phases"] if p["name"] == "coarse_segmentation")
grid = report["grid"]
print(f"{hall:<8} {scans:>6} {report['survey_points']:>12} {candidates:>11} {ingest_s:>9.1f} "
      f"{report['seconds']:>8.1f} {report['seconds'] / scans:>9.3f} {peak_kib // 1024:>8} "
      f"{grid['width'] * grid['height']:>11}")
PY
  rm -rf "$dir"
done
