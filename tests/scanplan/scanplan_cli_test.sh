#!/usr/bin/env bash
# `scanforge scanplan` end to end on a small plan.json: every deliverable written, the exit codes
# (0 done, 2 for a bad flag, a bad value or a bad plan) and nothing left behind on failure.
# Usage: scanplan_cli_test.sh SCANFORGE_BIN SEEDS_DIR
set -uo pipefail
bin="$1"
seeds="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failed=0
fail() { echo "FAIL: $*" >&2; failed=1; }

"$bin" scanplan --plan="$seeds/plan.json" --out="$work/out" --lines_per_m2=20 >"$work/stdout" 2>"$work/stderr"
rc=$?
[[ $rc -eq 0 ]] || fail "scanplan exited $rc: $(cat "$work/stderr")"
for f in stations.json stations.csv stations.dxf coverage.png scanplan.json; do
  [[ -s "$work/out/$f" ]] || fail "missing $f"
done
grep -q '"stations": \[' "$work/out/stations.json" || fail "stations.json has no stations"
head -1 "$work/out/stations.csv" | grep -qx 'order,x,y' || fail "stations.csv header"
[[ "$(head -c 8 "$work/out/coverage.png" | od -An -tx1 | tr -d ' \n')" == 89504e470d0a1a0a ]] ||
  fail "coverage.png is not a PNG"
grep -q "stations (greedy" "$work/stdout" || fail "no summary line: $(cat "$work/stdout")"

# A manual placement.
"$bin" scanplan --plan="$seeds/plan.json" --stations="$seeds/stations.csv" --out="$work/eval" \
  >"$work/stdout" 2>/dev/null || fail "evaluation exited $?"
grep -q '"mode": "evaluate"' "$work/eval/scanplan.json" || fail "evaluation report mode"

"$bin" scanplan --plan="$seeds/plan.json" --out="$work/x" --no_such_flag >/dev/null 2>&1
[[ $? -eq 2 ]] || fail "an unknown flag did not exit 2"
"$bin" scanplan --plan="$seeds/plan.json" --out="$work/x" --overlap=big >/dev/null 2>&1
[[ $? -eq 2 ]] || fail "a bad value did not exit 2"
err="$("$bin" scanplan --plan="$seeds/plan.json" --out="$work/x" --min_incidence_deg=89 2>&1)"
[[ $? -eq 2 ]] || fail "theta_min >= theta_max did not exit 2"
grep -q "theta_min" <<<"$err" || fail "the error does not name theta_min: $err"
"$bin" scanplan --out="$work/x" >/dev/null 2>&1
[[ $? -eq 2 ]] || fail "a missing --plan did not exit 2"
echo '{"segments": [[[0, 0], [1, 0]], [[1, 0], [1, 1]]]}' >"$work/open.json"
err="$("$bin" scanplan --plan="$work/open.json" --out="$work/open" 2>&1)"
[[ $? -eq 2 ]] || fail "an open outline did not exit 2"
grep -q "open outline" <<<"$err" || fail "the error does not name the open outline: $err"
[[ ! -e "$work/open/stations.json" ]] || fail "a failed run left deliverables"
grep -q -- "--lines_per_m2" <<<"$("$bin" scanplan --help)" || fail "--help lacks --lines_per_m2"

if [[ $failed -eq 0 ]]; then echo "1 passed, 0 failed"; else echo "0 passed, 1 failed"; fi
exit $failed
