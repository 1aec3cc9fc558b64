#!/usr/bin/env bash
# scanforge's per-command flags: each command's --help shows only its flags, and a flag that
# belongs to another command (or the gateway) fails the command with a usage error.
# Usage: service_command_flags_test.sh SCANFORGE_BIN
set -uo pipefail
bin="$1"
failed=0
fail() { echo "FAIL: $*" >&2; failed=1; }

for command in ingest ground floorplan collision scanplan export clean submit jobs watch fetch cancel health upload serve; do
  help="$("$bin" "$command" --help)" || fail "$command --help exited $?"
  grep -q "^Usage: scanforge $command" <<<"$help" || fail "$command --help has no usage line"
  if [[ "$command" != serve ]] && grep -q -- "--lease_ms\|--tokens_file\|--sync_writes" <<<"$help"; then
    fail "$command --help lists a gateway flag"
  fi
done
grep -q -- "--grow_radius" <<<"$("$bin" ground --help)" || fail "ground --help lacks --grow_radius"
grep -q -- "--survey" <<<"$("$bin" ground --help)" || fail "ground --help lacks --survey"
for flag in --survey --vehicle --path --out --input --ground --floor_margin; do
  grep -q -- "$flag" <<<"$("$bin" collision --help)" || fail "collision --help lacks $flag"
done

"$bin" ground --kind=x --lease_ms=5 --out=/tmp/x >/dev/null 2>&1
[[ $? -eq 2 ]] || fail "ground with another command's flags did not exit 2"
"$bin" ingest --grow_radius=0.1 x.e57 >/dev/null 2>&1
[[ $? -eq 2 ]] || fail "ingest with a ground flag did not exit 2"
bad_value="$("$bin" ground --max_slope=steep --out=/tmp/x a.e57 2>&1)"
grep -q -- "--max_slope: 'steep' is not a number" <<<"$bad_value" ||
  fail "a bad value's error does not name its flag: $bad_value"

if [[ $failed -eq 0 ]]; then echo "1 passed, 0 failed"; else echo "0 passed, 1 failed"; fi
exit $failed
