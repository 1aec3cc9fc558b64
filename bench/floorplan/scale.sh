#!/usr/bin/env bash
# Speed and memory of the floor plan job (`scanforge floorplan --survey --ground`: ray tracing in
# sub-grids, moving objects, structural elements, plan images, refinement, every deliverable) on
# simulated halls of growing size, against the thesis's simplified variant (unknown = empty).
#   bash bench/floorplan/scale.sh BUILD_DIR [HALLS]   HALLS default "28x14 56x42 84x56"
# Each hall is simulated at STEP_MRAD (default 2.5) with a 7 m station grid, ingested offline,
# its ground computed once; then the plan runs under /usr/bin/time, default and --unknown=empty.
# 84x56 (95 stations, ~250 M points) needs ~9 GB of free disk.
# WORK=DIR keeps each hall's ingested survey and ground under DIR/HALL and reuses them on the next
# run, so two builds are compared on the same survey without simulating it again. PLAN_FLAGS adds
# flags to both plans (e.g. --saturated_run=-1). The last columns are the grid's F, E and U voxels
# and the moving points: two builds that should give the same grid are checked on them.
set -euo pipefail

cli="${1:-build}/tools/cli/scanforge"
halls="${2:-28x14 56x42 84x56}"
[[ -x "$cli" ]] || { echo "scale: no $cli; build it first" >&2; exit 1; }
if [[ -n "${WORK:-}" ]]; then
  work="$WORK"
  mkdir -p "$work"
else
  work="$(mktemp -d "${TMPDIR:-/tmp}/scanforge-floorplan-scale.XXXXXX")"
  trap 'rm -rf "$work"' EXIT
fi

printf '%-8s %-10s %6s %12s %7s %8s %8s %8s %8s %9s %8s %9s %9s %10s %9s %7s\n' hall unknown \
  scans points r_v rays_s trace_s refine_s total_s Mpoints/s cpu_s peak_MiB F E U moving
for hall in $halls; do
  dir="$work/$hall"
  if [[ ! -f "$dir/ground.log" ]]; then
    rm -rf "$dir"
    mkdir -p "$dir"
    "$cli" simulate --out="$dir/sim" --hall="$hall" --station_spacing=7 \
      --step_mrad="${STEP_MRAD:-2.5}" --format=e57 >"$dir/simulate.log" 2>&1
    "$cli" ingest "$dir/sim/points.e57" --data_dir="$dir/data" >"$dir/ingest.log" 2>&1
    rm -rf "$dir/sim"
    survey=$(tail -1 "$dir/ingest.log")
    "$cli" ground --survey="$survey" --data_dir="$dir/data" --out="$dir/ground" --skip_las \
      --skip_e57 >"$dir/ground.log" 2>&1
  fi
  survey=$(tail -1 "$dir/ingest.log")
  for unknown in structural empty; do
    /usr/bin/time -v "$cli" floorplan --survey="$survey" --data_dir="$dir/data" \
      --ground="$dir/ground" --out="$dir/plan-$unknown" --unknown="$unknown" ${PLAN_FLAGS:-} \
      >"$dir/plan-$unknown.log" 2>"$dir/time-$unknown.log"
    peak_kib=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$dir/time-$unknown.log")
    # User and system seconds: on a machine shared with other work they say more than the clock.
    cpu_s=$(awk -F': ' '/(User|System) time/ { s += $2 } END { print s }' "$dir/time-$unknown.log")
    python3 - "$dir/plan-$unknown/floorplan_report.json" "$hall" "$unknown" "$peak_kib" "$cpu_s" \
      <<'PY'
import json, sys
r, hall, unknown, peak_kib = json.load(open(sys.argv[1])), sys.argv[2], sys.argv[3], int(sys.argv[4])
cpu_s = float(sys.argv[5])
phase = {p["name"]: p["seconds"] for p in r["phases"]}
print(f"{hall:<8} {unknown:<10} {len(r['moving']):>6} {int(r['points']):>12} {r['voxel_size']:>7.3f} "
      f"{phase['rays']:>8.1f} {phase['ray_tracing']:>8.1f} {phase['refinement']:>8.1f} "
      f"{r['seconds']:>8.1f} {r['points_per_second'] / 1e6:>9.2f} {cpu_s:>8.1f} {peak_kib // 1024:>9} "
      f"{int(r.get('voxels_full', 0)):>9} {int(r.get('voxels_empty', 0)):>10} "
      f"{int(r.get('voxels_unknown', 0)):>9} {int(r.get('moving_points', 0)):>7}")
PY
    rm -rf "$dir/plan-$unknown"
  done
  [[ -n "${WORK:-}" ]] || rm -rf "$dir"
done
