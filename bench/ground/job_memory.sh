#!/usr/bin/env bash
# Peak memory and time of the whole ground job (`scanforge ground --survey`: segmentation,
# classification into LAS + E57, tiled gap filling, deviation map, regions, flatness over the
# floor, PNGs) on simulated halls that grow with the stations at 49 m² a station.
#   bash bench/ground/job_memory.sh BUILD_DIR [HALLS]     HALLS default "28x14 42x28 56x42"
# Each hall is simulated at 2.5 mrad (STEP_MRAD) with a 7 m station grid, ingested offline into its own data
# directory, then the job runs under /usr/bin/time; the store and outputs are removed afterwards.
set -euo pipefail

cli="${1:-build}/tools/cli/scanforge"
halls="${2:-28x14 42x28 56x42}"
[[ -x "$cli" ]] || { echo "job_memory: no $cli; build it first" >&2; exit 1; }
work="$(mktemp -d "${TMPDIR:-/tmp}/scanforge-job-memory.XXXXXX")"
trap '[[ -n "${KEEP:-}" ]] || rm -rf "$work"' EXIT

printf '%-8s %8s %12s %10s %10s %10s %12s\n' hall scans points ingest_s job_s peak_MiB grid_cells
for hall in $halls; do
  dir="$work/$hall"
  "$cli" simulate --out="$dir/sim" --hall="$hall" --station_spacing=7 --step_mrad="${STEP_MRAD:-2.5}" \
    --format=e57 >"$dir.simulate.log" 2>&1
  start=$(date +%s.%N)
  "$cli" ingest "$dir/sim/points.e57" --data_dir="$dir/data" >"$dir.ingest.log" 2>&1
  ingest_s=$(echo "$(date +%s.%N) - $start" | bc)
  survey=$(tail -1 "$dir.ingest.log")
  /usr/bin/time -v "$cli" ground --survey="$survey" --data_dir="$dir/data" --out="$dir/out" \
    --flatness=din18202-row3 >"$dir.ground.log" 2>"$dir.time.log"
  job_s=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$dir.time.log")
  peak_kib=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$dir.time.log")
  points=$(python3 -c "import json;r=json.load(open('$dir/out/ground.json'));print(r['survey_points'])")
  scans=$(python3 -c "import json;r=json.load(open('$dir/out/ground.json'));print(len(r['virtual_points']))")
  cells=$(python3 -c "import json;g=json.load(open('$dir/out/ground.json'))['grid'];print(g['width']*g['height'])")
  printf '%-8s %8s %12s %10.1f %10s %10d %12s\n' "$hall" "$scans" "$points" "$ingest_s" "$job_s" \
    $((peak_kib / 1024)) "$cells"
  rm -rf "$dir"
done
