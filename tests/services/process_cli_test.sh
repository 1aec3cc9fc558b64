#!/usr/bin/env bash
# `scanforge process`: files uploaded and the pipeline run in one step, embedded (--data_dir),
# every deliverable fetched into DIR/<kind>/; an unknown deliverable is a usage error.
# Usage: process_cli_test.sh SCANFORGE_BIN
set -uo pipefail
bin="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
failed=0
fail() { echo "FAIL: $*" >&2; failed=1; }

"$bin" simulate --out="$tmp/sim" --hall=12x10 --layout=empty --ramp_rise=0 --station_spacing=6 \
  --step_mrad=6 --format=e57 >/dev/null 2>&1 || { echo "FAIL: simulate" >&2; exit 1; }

"$bin" process "$tmp/sim/points.e57" --out="$tmp/out" --data_dir="$tmp/data" \
  --deliverables=ground,floorplan,scanplan --floorplan_params='{"height_limits": [0.1, 2.5]}' \
  >"$tmp/paths" 2>"$tmp/log" || fail "process exited $?: $(tail -5 "$tmp/log")"
for file in ingest/ingest.json ground/height_map.png ground/ground.json floorplan/floorplan.dxf \
  floorplan/floorplan.json scanplan/stations.json; do
  [[ -s "$tmp/out/$file" ]] || fail "no $file"
  grep -qx "$tmp/out/$file" "$tmp/paths" || fail "$file not printed"
done
grep -q '"H2500"' "$tmp/out/floorplan/floorplan.json" || fail "no H2500 layer in floorplan.json"
# The scan plan evaluated the survey's own four stations.
[[ $(grep -c '"order"' "$tmp/out/scanplan/stations.json") -eq 4 ]] ||
  fail "stations.json does not hold the survey's 4 stations: $(cat "$tmp/out/scanplan/stations.json")"
# The floor plan ran after the ground job, on the survey the ingest made.
survey=$(sed -n 's/.*"survey_id": "\([^"]*\)".*/\1/p' "$tmp/out/ingest/ingest.json")
grep -q "survey $survey: jobs" "$tmp/log" || fail "the chain did not name survey $survey"

"$bin" process "$tmp/sim/points.e57" --out="$tmp/out2" --data_dir="$tmp/data" \
  --deliverables=teleport >/dev/null 2>&1
[[ $? -eq 2 ]] || fail "an unknown deliverable is not a usage error"
exit "$failed"
