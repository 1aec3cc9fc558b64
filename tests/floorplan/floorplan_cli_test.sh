#!/usr/bin/env bash
# `scanforge floorplan` end to end on a small simulated hall: every deliverable, the DXF read
# back by an independent reader (ezdxf: the layers, closed polylines, metres), and bad input
# refused with nothing written.
# Usage: floorplan_cli_test.sh SCANFORGE_BIN
set -uo pipefail
bin="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failed=0
fail() { echo "FAIL: $*" >&2; failed=1; }

"$bin" simulate --out="$work/sim" --hall=16x12 --station_spacing=6 --step_mrad=8 --format=e57 \
  >/dev/null 2>&1 || { echo "FAIL: simulate" >&2; exit 1; }
"$bin" floorplan "$work/sim/points.e57" --data_dir="$work/data" --out="$work/plan" \
  --height_limits=2.5,0.5 >"$work/out.txt" 2>&1 || { cat "$work/out.txt"; echo "FAIL: floorplan" >&2; exit 1; }
for f in floorplan.dxf floorplan.json floorplan_H500.png floorplan_H2500.png structural.png \
  moving_points.las floorplan_report.json ground/ground.json ground/height_grid.f32; do
  [[ -s "$work/plan/$f" ]] || fail "no $f"
done
ls -a "$work/plan" | grep -q '^\.floorplan-' && fail "the staging directory was left behind"

/usr/bin/python3 - "$work/plan/floorplan.dxf" "$work/plan/floorplan.json" <<'PY' || failed=1
import json, sys
import ezdxf
doc = ezdxf.readfile(sys.argv[1])
layers = {layer.dxf.name for layer in doc.layers}
for name in ("H500", "H2500", "STRUCTURAL"):
    assert name in layers, f"no layer {name}: {sorted(layers)}"
assert doc.header.get("$INSUNITS") == 6, "units are not metres"
lines = list(doc.modelspace().query("LWPOLYLINE"))
by_layer = {}
for line in lines:
    assert line.closed, "an open polyline"
    by_layer.setdefault(line.dxf.layer, []).append(line)
plan = json.load(open(sys.argv[2]))
for layer in plan["layers"]:
    dxf = by_layer.get(layer["name"], [])
    assert len(dxf) == len(layer["polylines"]), f"{layer['name']}: {len(dxf)} in the DXF, {len(layer['polylines'])} in the JSON"
    assert sum(len(l) for l in dxf) == sum(len(p["points"]) for p in layer["polylines"])
h2500 = by_layer["H2500"]
assert h2500, "no contour at 2.5 m"
# The hall's inner outline (16 m long) is one of them.
spans = [(max(p[0] for p in l.get_points()) - min(p[0] for p in l.get_points()),
          max(p[1] for p in l.get_points()) - min(p[1] for p in l.get_points())) for l in h2500]
assert any(w > 15.5 and h > 11 for w, h in spans), f"no hall outline: {spans[:5]}"
PY

# Bad input: a height limit below the voxel, an unknown mode; nothing written.
"$bin" floorplan "$work/sim/points.e57" --data_dir="$work/data" --out="$work/bad" \
  --height_limits=0.03 >/dev/null 2>"$work/err.txt"
[[ $? -eq 2 ]] || fail "a height limit below r_v did not exit 2"
grep -q "height_limits" "$work/err.txt" || fail "the error does not name height_limits: $(cat "$work/err.txt")"
[[ ! -e "$work/bad" ]] || fail "a refused job wrote $work/bad"
"$bin" floorplan --survey=nope --data_dir="$work/data" --out="$work/bad" >/dev/null 2>&1
[[ $? -ne 0 ]] || fail "an unknown survey did not fail"
[[ ! -e "$work/bad" ]] || fail "a failed job wrote $work/bad"
"$bin" floorplan "$work/sim/points.e57" --data_dir="$work/data" --out="$work/bad" \
  --unknown=maybe >/dev/null 2>&1
[[ $? -eq 2 ]] || fail "--unknown=maybe did not exit 2"

exit "$failed"
