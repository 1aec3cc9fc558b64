#!/usr/bin/env bash
# `scanforge collision` end to end on a simulated empty hall: collisions.json in the exchange
# format with the wall found, the layout deliverables, and bad input named with nothing written.
# Usage: collision_cli_test.sh SCANFORGE_BIN
set -uo pipefail
bin="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
failed=0
fail() { echo "FAIL: $*" >&2; failed=1; }

"$bin" simulate --out=sim --hall=16x10 --layout=empty --ramp_rise=0 --step_mrad=3 --format=e57 \
  >/dev/null 2>&1 || { echo "FAIL: simulate"; exit 1; }
"$bin" ground sim/points.e57 --data_dir=data --out=ground --skip_las --skip_e57 >/dev/null 2>&1 ||
  { echo "FAIL: ground"; exit 1; }
survey="$(python3 -c "import json; print(json.load(open('ground/ground.json'))['survey_id'])")"

cat >vehicle.json <<'JSON'
{"name": "fork-agv",
 "parts": [{"name": "chassis", "vertices": [[0, -0.75, 0.08], [2, -0.75, 0.08], [2, 0.75, 0.08],
            [0, 0.75, 0.08], [0, -0.75, 2], [2, -0.75, 2], [2, 0.75, 2], [0, 0.75, 2]]},
           {"name": "mast", "vertices": [[-0.3, -0.4, 0.1], [0, -0.4, 0.1], [0, 0.4, 0.1],
            [-0.3, 0.4, 0.1], [-0.3, -0.4, 2.5], [0, -0.4, 2.5], [0, 0.4, 2.5], [-0.3, 0.4, 2.5]]}],
 "safety_zones": [{"name": "normal", "polygon": [[-0.5, -1], [3, -1], [3.5, 0], [3, 1], [-0.5, 1]],
                   "z_min": 0.10, "z_max": 0.15}]}
JSON
# Towards the west wall (x = 0): the zone reaches it first, then the chassis.
cat >path.json <<'JSON'
{"step": 0.05, "segments": [
  {"type": "line", "from": [8, 4], "to": [1.5, 4], "safety_zone": "normal", "direction": "forward"},
  {"type": "curve", "points": [[1.5, 4], [2, 4.2], [2.5, 4.6], [2.8, 5]], "direction": "backward"}]}
JSON
"$bin" collision --survey="$survey" --data_dir=data --ground=ground --vehicle=vehicle.json \
  --path=path.json --out=out >log 2>&1 || fail "collision exited $?: $(tail -3 log)"
for f in collisions.json layout.png summary.csv collision.json; do
  [[ -s "out/$f" ]] || fail "out/$f missing"
done
python3 - out/collisions.json <<'PY' || fail "collisions.json is not in the exchange format"
import json, sys
d = json.load(open(sys.argv[1]))
assert set(d) == {"poses", "events", "summary"}, set(d)
for p in d["poses"]:
    assert set(p) == {"index", "segment", "s", "position", "rotation", "clearance"}, set(p)
    assert len(p["position"]) == 3 and len(p["rotation"]) == 3
    assert all(len(r) == 3 for r in p["rotation"])
    assert p["clearance"] is None or 0 <= p["clearance"] < 1
for e in d["events"]:
    key = "zone" if e["kind"] == "safety_zone" else "part"
    assert e["kind"] in ("safety_zone", "part_obb", "part"), e
    assert set(e) == {"pose", "kind", key, "point"}, e
kinds = {(e["kind"], e.get("part", e.get("zone"))) for e in d["events"]}
assert ("safety_zone", "normal") in kinds and ("part", "chassis") in kinds, kinds
s = d["summary"]
assert set(s) == {"poses", "poses_in_collision", "first_collision_s"}
assert s["poses"] == len(d["poses"]) and s["poses_in_collision"] > 0
first = min(e["pose"] for e in d["events"])
assert abs(s["first_collision_s"] - d["poses"][first]["s"]) < 1e-9
# The first segment drives -x forward: the rotation's x column points along -x.
assert d["poses"][0]["rotation"][0][0] < -0.99
PY

# Bad input: a zone that is not star-shaped, a path off the floor. Nothing is written.
sed 's/\[\[-0.5, -1\], \[3, -1\], \[3.5, 0\], \[3, 1\], \[-0.5, 1\]\]/[[0,0],[3,0],[3,3],[2,3],[2,1],[1,1],[1,3],[0,3]]/' \
  vehicle.json >comb.json
message="$("$bin" collision --survey="$survey" --data_dir=data --ground=ground --vehicle=comb.json \
  --path=path.json --out=bad1 2>&1)"
[[ $? -eq 1 ]] || fail "a comb zone did not fail"
grep -q "safety zone 'normal'.*not star-shaped" <<<"$message" || fail "zone not named: $message"
[[ ! -e bad1 ]] || fail "bad1 was written"
sed 's/"from": \[8, 4\]/"from": [40, 4]/' path.json >off.json
message="$("$bin" collision --survey="$survey" --data_dir=data --ground=ground --vehicle=vehicle.json \
  --path=off.json --out=bad2 2>&1)"
grep -q "path segment 0: sample 0 at (40.000, 4.000) is off the surveyed floor" <<<"$message" ||
  fail "segment not named: $message"
[[ ! -e bad2 ]] || fail "bad2 was written"

if [[ $failed -eq 0 ]]; then echo "1 passed, 0 failed"; else echo "0 passed, 1 failed"; fi
exit $failed
