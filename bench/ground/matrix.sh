#!/usr/bin/env bash
# The ground robustness matrix: our segmentation (job defaults: lengths from the spacing, ramps)
# and PCL's approximate PMF on surveys our simulator makes in many ways, one row per survey.
# PMF runs at each cell size in PMF_CELLS and the best F1 is kept, as a user would tune it.
#
# Usage: bench/ground/matrix.sh BUILD_DIR [ROWS]   ROWS: "all" (default) or a grep pattern
# Prints one line per row: name, then ours and PMF's P / R / F1 and seconds.
set -uo pipefail
build="${1:?usage: matrix.sh BUILD_DIR [ROWS]}"
filter="${2:-all}"
bin="$build/bench/ground/pmf_compare"
PMF_CELLS="${PMF_CELLS:-0.1 0.25 0.5 1}"

# The issue's surveys from an independent simulator: a 2 mm + 10 ppm scanner, mixed pixels on
# half the edge rays, outliers, tilt (the noisy_* rows, sized like end_to_end.sh's).
NOISY="--range_noise_mm=2 --range_noise_ppm=10 --mixed_pixels=0.5 --outliers=0.0001 --tilt_deg=0.02"
rows=(
  "1.2mrad       --step_mrad=1.2"
  "2.5mrad       --step_mrad=2.5"
  "5mrad         --step_mrad=5 --spacing=6"
  "10mrad        --step_mrad=10 --spacing=8 --hall=24x16"
  "15mrad        --step_mrad=15 --spacing=8 --hall=24x16"
  "spacing4      --step_mrad=5 --spacing=4"
  "spacing12     --step_mrad=5 --spacing=12 --hall=30x20"
  "registration  --step_mrad=5 --spacing=6 --registration_mm=2 --registration_deg=0.005"
  "tilt          --step_mrad=5 --spacing=6 --tilt_deg=0.02"
  "artefacts     --step_mrad=5 --spacing=6 --mixed_pixels=0.5 --outliers=0.0001 --range_noise_mm=2"
  "steep_floor   --step_mrad=5 --spacing=6 --steep_floor"
  "ramp15        --step_mrad=5 --spacing=6 --steep_floor --ramp_slope=0.15"
  "pit           --step_mrad=5 --spacing=6 --pit_depth=0.5"
  "mixed_steps   --step_mrad=5 --spacing=6 --station_steps_mrad=2.5,10"
  "high_bay      --step_mrad=5 --spacing=6 --layout=high_bay --hall=24x16"
  "production    --step_mrad=5 --spacing=6 --layout=production --hall=24x16"
  "high_bay_2.5  --step_mrad=2.5 --spacing=6 --layout=high_bay --hall=24x16"
  "production_2.5 --step_mrad=2.5 --spacing=6 --layout=production --hall=24x16"
  "noisy_8mrad   --step_mrad=8 --hall=30x20 --spacing=10 $NOISY"
  "noisy_10mrad  --step_mrad=10 --hall=40x20 --spacing=8 --registration_mm=1 --registration_deg=0.002 $NOISY"
  "noisy_12mrad  --step_mrad=12 --hall=40x30 --spacing=7 $NOISY"
  "noisy_15mrad  --step_mrad=15 --hall=50x30 --spacing=6 --registration_mm=1 --registration_deg=0.002 $NOISY"
)

printf "%-13s | %-34s | %-34s\n" row "ours: P / R / F1, s" "PMF approximate, best cell: P / R / F1, s"
field() { cut -d'|' -f"$1" <<<"$2"; }
for row in "${rows[@]}"; do
  name="${row%% *}"
  args="${row#* }"
  if [[ "$filter" != all ]] && ! grep -q -- "$filter" <<<"$name"; then continue; fi
  # shellcheck disable=SC2086
  ours=$("$bin" $args --exact_voxels_mm= --approximate=false 2>/dev/null | grep '^summary: ours' | tail -1)
  best="" best_f1=0
  for cell in $PMF_CELLS; do
    # shellcheck disable=SC2086
    pmf=$("$bin" $args --exact_voxels_mm= --ours=false --cell_size="$cell" 2>/dev/null |
      grep '^summary: PMF' | tail -1)
    f1=$(field 5 "$pmf")
    if [[ -n "$f1" ]] && awk -v a="$f1" -v b="$best_f1" 'BEGIN{exit !(a > b)}'; then
      best="$pmf|$cell" best_f1="$f1"
    fi
  done
  printf "%-13s | %-34s | %-34s\n" "$name" \
    "$(field 3 "$ours") / $(field 4 "$ours") / $(field 5 "$ours"), $(field 6 "$ours") s" \
    "$(field 3 "$best") / $(field 4 "$best") / $(field 5 "$best"), $(field 6 "$best") s (cell $(field 7 "$best"))"
done
