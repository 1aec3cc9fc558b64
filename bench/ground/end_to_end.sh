#!/usr/bin/env bash
# The ground job end to end against PCL's approximate PMF, on sparse surveys of 1-2 M points
# like the five an independent simulator made for issue #14 (8-15 mrad, 6-30 stations 6-10 m
# apart, 2 mm + 10 ppm range noise, mixed pixels at edges, outliers, tilt, registration error,
# slopes, a ramp, a pit, a mezzanine with stations on it).
#
# Ours: `scanforge ground SURVEY.ptx --out=DIR`: the PTX read and tiled into a fresh store, the
# segmentation, classified.las, ground.e57, the filled height grid and its provenance, the
# deviation map, the analysis and the three PNGs. PMF: pcl_progressive_morphological_filter
# -approximate on the same points as a binary PCD (its fastest input), at cells 1 m and 0.5 m
# (its best F1 on the matrix rows; bench/ground/README.md), writing its ground as PCD. Both
# under /usr/bin/time: wall seconds and peak RSS. One run each.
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
printf "%-10s | %9s | %6s | %-24s | %-24s | %-24s\n" row points scans "ours s (MiB), M pts/s" \
  "PMF 1 m s (MiB), ratio" "PMF 0.5 m s (MiB), ratio"
for row in "${rows[@]}"; do
  name="${row%% *}" args="${row#* }"
  dir="$work/$name"
  rm -rf "$dir"
  # shellcheck disable=SC2086
  "$scanforge" simulate --out="$dir/ptx" --format=ptx $args $common >>"$work/log" 2>&1
  # shellcheck disable=SC2086
  "$scanforge" simulate --out="$dir/pcd" --format=pcd $args $common >>"$work/log" 2>&1
  points=$(awk '/^POINTS/ {print $2 + 0; exit}' "$dir/pcd/points.pcd")
  scans=$(grep -c '"origin"' "$dir/ptx/survey.json" || true)
  read -r ours ours_mib <<<"$(timed "$scanforge" ground "$dir/ptx/points.ptx" --out="$dir/ours")"
  out=("$(printf "%.2f (%s), %.2f" "$ours" "$ours_mib" "$(awk -v n="$points" -v s="$ours" 'BEGIN{print n / s / 1e6}')")")
  for cell in 1 0.5; do
    read -r s mib <<<"$(timed "$pmf" "$dir/pcd/points.pcd" "$dir/pmf.pcd" -approximate 1 \
      -cell_size "$cell" -max_window_size 3 -slope 0.5 -initial_distance 0.02 -max_distance 0.1)"
    out+=("$(printf "%.2f (%s), %.2f" "$s" "$mib" "$(awk -v a="$ours" -v b="$s" 'BEGIN{print a / b}')")")
  done
  printf "%-10s | %9s | %6s | %-24s | %-24s | %-24s\n" "$name" "$points" "$scans" "${out[@]}"
  rm -rf "$dir/ptx" "$dir/pcd" "$dir/pmf.pcd"
done
echo "ratio: ours / PMF wall seconds (below 1: ours faster). Logs: $work/log"
