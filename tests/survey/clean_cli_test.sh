#!/usr/bin/env bash
# `scanforge clean` and `scanforge export` offline on a data directory: a region cleaned, listed
# and undone; the export leaves the cleaned points out (E57, read back by web-e57, an independent
# reader) or classifies them (LAS, class 7); bad regions are usage or argument errors.
# Usage: clean_cli_test.sh SCANFORGE_BIN WEB_E57_DIR WEB_E57_SCRIPT
set -uo pipefail
bin="$1"
web_e57_dir="$2"
web_e57_script="$3"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
failed=0
fail() { echo "FAIL: $*" >&2; failed=1; }
data="--data_dir=$tmp/data"

"$bin" simulate --out="$tmp/sim" --hall=16x12 --station_spacing=6 --step_mrad=10 --format=e57 \
  >/dev/null 2>&1 || { echo "FAIL: simulate" >&2; exit 1; }
survey="$("$bin" ingest "$data" "$tmp/sim/points.e57" 2>/dev/null)" || { echo "FAIL: ingest" >&2; exit 1; }

# Points of an export: its second field.
points_of() { "$bin" export "$data" --survey="$survey" "$@" | cut -f2 | cut -d' ' -f1; }
all="$(points_of --out="$tmp/all.e57")"
[[ "$all" -gt 0 ]] || fail "export of the whole survey wrote '$all' points"

preview="$("$bin" clean "$data" --survey="$survey" --polygon="3,3;6,3;6,6;3,6" --z_max=1 --preview)" ||
  fail "preview exited $?"
out="$("$bin" clean "$data" --survey="$survey" --polygon="3,3;6,3;6,6;3,6" --z_max=1 --note=pallets)" ||
  fail "clean exited $?"
[[ "$(cut -f1,2,3 <<<"$out")" == $'1\tc1\tREMOVE' ]] || fail "clean printed '$out'"
changed="$(grep -o '[0-9]* changed' <<<"$out" | cut -d' ' -f1)"
[[ "$changed" -gt 0 ]] || fail "the region changed no point: $out"
grep -q "$changed changed" <<<"$preview" || fail "preview '$preview' differs from '$out'"

cleaned="$(points_of --out="$tmp/cleaned.e57")"
[[ "$cleaned" -eq $((all - changed)) ]] || fail "cleaned export: $cleaned points, want $all - $changed"
# web-e57 reads as many points as we wrote.
if [[ ! -f "$web_e57_dir/node_modules/web-e57/e57_bg.wasm" ]]; then
  npm ci --prefix "$web_e57_dir" --no-audit --no-fund >/dev/null 2>&1 || fail "npm ci in $web_e57_dir"
fi
read_back="$(node "$web_e57_script" "$tmp/cleaned.e57" | awk '{ n += $3 } END { print n }')"
[[ "$read_back" -eq "$cleaned" ]] || fail "web-e57 read $read_back points of $cleaned"

# LAS with classes: every point, the cleaned ones class 7.
classified="$(points_of --out="$tmp/classified.las" --classify)"
[[ "$classified" -eq "$all" ]] || fail "classified export: $classified points, want $all"
python3 - "$tmp/classified.las" "$changed" <<'PY' || fail "classified LAS classes"
import struct, sys
data = open(sys.argv[1], "rb").read()
offset, = struct.unpack_from("<I", data, 96)
fmt, length, count = struct.unpack_from("<BHI", data, 104)
at = 16 if fmt >= 6 else 15
classes = [data[offset + i * length + at] & (0xFF if fmt >= 6 else 0x1F) for i in range(count)]
noise = classes.count(7)
if noise != int(sys.argv[2]):
    sys.exit(f"{noise} points of class 7, want {sys.argv[2]}")
PY
"$bin" export "$data" --survey="$survey" --out="$tmp/x.e57" --classify >/dev/null 2>&1
[[ $? -eq 2 ]] || fail "--classify with E57 is not a usage error"

listed="$("$bin" clean "$data" --survey="$survey" --list)" || fail "list exited $?"
grep -q "^1  *c1  *REMOVE  *active .*pallets" <<<"$listed" || fail "list: $listed"
undone="$("$bin" clean "$data" --survey="$survey" --undo=1)" || fail "undo exited $?"
[[ "$(cut -f1,2,3 <<<"$undone")" == $'2\tc1\tundone' ]] || fail "undo printed '$undone'"
[[ "$(points_of --out="$tmp/restored.e57")" -eq "$all" ]] || fail "undo did not restore the points"
history="$("$bin" clean "$data" --survey="$survey" --list --history)"
[[ "$(grep -c ' c1 ' <<<"$history")" -eq 2 ]] || fail "history: $history"

# Bad input: usage errors exit 2, refused regions 1 naming the field.
"$bin" clean "$data" --survey="$survey" --polygon="0,0;1,x;1,1" >/dev/null 2>&1
[[ $? -eq 2 ]] || fail "a vertex that is not x,y is not a usage error"
"$bin" clean "$data" --survey="$survey" --list --undo=1 >/dev/null 2>&1
[[ $? -eq 2 ]] || fail "--list with --undo is not a usage error"
err="$("$bin" clean "$data" --survey="$survey" --polygon="0,0;1,1;1,0;0,1" 2>&1)"
[[ $? -eq 1 ]] && grep -q "polygon" <<<"$err" || fail "a bowtie: $err"
err="$("$bin" clean "$data" --survey="$survey" --polygon="0,0;1,0;1,1" --z_min=2 --z_max=1 2>&1)"
[[ $? -eq 1 ]] && grep -q "z_min" <<<"$err" || fail "z_min above z_max: $err"
err="$("$bin" clean "$data" --survey="$survey" --polygon="0,0;1,0;1,1" --relative_to_floor 2>&1)"
[[ $? -eq 1 ]] && grep -q "no ground result" <<<"$err" || fail "relative without ground: $err"

if [[ $failed -eq 0 ]]; then echo "1 passed, 0 failed"; else echo "0 passed, 1 failed"; fi
exit $failed
