#!/usr/bin/env bash
# The ground job end to end against PCL's approximate PMF, on sparse surveys of 1-2 M points
# like the five an independent simulator made for issue #14 (8-15 mrad, 6-30 stations 6-10 m
# apart, 2 mm + 10 ppm range noise, mixed pixels at edges, outliers, tilt, registration error,
# slopes, a ramp, a pit, a mezzanine with stations on it).
#
# Ours: `scanforge ground SURVEY.ptx --out=DIR`, and the same from E57 (the issue takes either:
# PTX in text, E57 binary): the file read and tiled into a fresh store (a
# data directory of its own, as a new user in an empty folder has), the segmentation,
# classified.las, ground.e57, the filled height grid and its provenance, the deviation map, the
# analysis and the three PNGs. PMF: pcl_progressive_morphological_filter -approximate on the
# same points as a binary PCD (its fastest input), at cells 1 m and 0.5 m (its best F1 on the
# matrix rows; bench/ground/README.md), writing its ground as PCD. Both under /usr/bin/time:
# wall seconds and peak RSS. One run each.
#
# Usage: bench/ground/end_to_end.sh BUILD_DIR [WORK_DIR]
set -euo pipefail
build="${1:?usage: end_to_end.sh BUILD_DIR [WORK_DIR]}"
work="${2:-$(mktemp -d)}"
mkdir -p "$work"
scanforge="$build/tools/cli/scanforge"
pmf=pcl_progressive_morphological_filter
command -v "$pmf" >/dev/null || { echo "end_to_end.sh: $pmf not found (apt install pcl-tools)" >&2; exit 1; }
common="--range_noise_mm=2 --range_noise_ppm=10 --mixed_pixels=0.5 --outliers=0.0001 --tilt_deg=0.02"
rows=(
  "8mrad       --step_mrad=8 --hall=30x20 --station_spacing=10"
  "10mrad      --step_mrad=10 --hall=40x20 --station_spacing=8 --registration_mm=1 --registration_deg=0.002"
  "12mrad      --step_mrad=12 --hall=40x30 --station_spacing=7"
  "15mrad      --step_mrad=15 --hall=50x30 --station_spacing=6 --registration_mm=1 --registration_deg=0.002"
  "mezzanine   --step_mrad=10 --hall=40x25 --station_spacing=8 --mezzanine_stations=2 --pit_depth=0.5 --ramp_slope=0.15"
)
timed() {  # prints "seconds rss_mib" of the command, its output to $work/log
  /usr/bin/time -f "%e %M" -o "$work/time" "$@" >>"$work/log" 2>&1
  awk '{printf "%.2f %.0f", $1, $2 / 1024}' "$work/time"
}
printf "%-10s | %9s | %5s | %-15s | %-15s | %-15s | %-15s | %s\n" row points scans \
  "ours PTX s (MiB)" "ours E57 s (MiB)" "PMF 1 m s (MiB)" "PMF 0.5 m s (MiB)" "ratio PTX, E57"
for row in "${rows[@]}"; do
  name="${row%% *}" args="${row#* }"
  dir="$work/$name"
  rm -rf "$dir"
  for format in ptx e57 pcd; do
    # shellcheck disable=SC2086
    "$scanforge" simulate --out="$dir/$format" --format="$format" $args $common >>"$work/log" 2>&1
  done
  points=$(awk '/^POINTS/ {print $2 + 0; exit}' "$dir/pcd/points.pcd")
  scans=$(grep -c '"origin"' "$dir/ptx/survey.json" || true)
  cells=() ours=()
  for format in ptx e57; do
    read -r s mib <<<"$(timed "$scanforge" ground "$dir/$format/points.$format" \
      --data_dir="$dir/store_$format" --out="$dir/ours_$format")"
    ours+=("$s")
    cells+=("$(printf "%.2f (%s)" "$s" "$mib")")
  done
  pmf_best=""
  for cell in 1 0.5; do
    read -r s mib <<<"$(timed "$pmf" "$dir/pcd/points.pcd" "$dir/pmf.pcd" -approximate 1 \
      -cell_size "$cell" -max_window_size 3 -slope 0.5 -initial_distance 0.02 -max_distance 0.1)"
    cells+=("$(printf "%.2f (%s)" "$s" "$mib")")
    pmf_best=$(awk -v a="$s" -v b="$pmf_best" 'BEGIN{print (b == "" || a < b) ? a : b}')
  done
  ratios=$(awk -v p="${ours[0]}" -v e="${ours[1]}" -v m="$pmf_best" \
    'BEGIN{printf "%.2f, %.2f", p / m, e / m}')
  printf "%-10s | %9s | %5s | %-15s | %-15s | %-15s | %-15s | %s\n" "$name" "$points" "$scans" \
    "${cells[@]}" "$ratios"
  rm -rf "$dir/ptx" "$dir/e57" "$dir/pcd" "$dir/pmf.pcd" "$dir"/store_*
done
echo "ratio: ours / PMF's faster cell, wall seconds (below 1: ours faster). Logs: $work/log"
