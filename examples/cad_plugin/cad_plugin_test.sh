#!/usr/bin/env bash
# Both CAD plugin examples against `scanforge serve` on a tiny simulated hall: they print the
# same first collision, the one the offline command finds.
# Usage: cad_plugin_test.sh SCANFORGE_BIN CPP_CLIENT PYTHON_MESSAGES_DIR
set -euo pipefail
bin="$1" cpp="$2" messages="$3"
here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d)"
server=""
on_exit() {
  [[ -n "$server" ]] && kill -TERM "$server" 2>/dev/null && wait "$server" || true
  rm -rf "$work"
}
trap on_exit EXIT
cd "$work"

"$bin" simulate --out=sim --hall=16x10 --layout=empty --ramp_rise=0 --step_mrad=6 --format=e57 \
  >/dev/null 2>&1
"$bin" serve --data_dir=data --listen=127.0.0.1:0 --http_listen=127.0.0.1:0 --port_file=port >serve.log 2>&1 &
server=$!
for _ in $(seq 200); do [[ -s port ]] && break; sleep 0.1; done
[[ -s port ]] || { echo "FAIL: serve wrote no port"; cat serve.log; exit 1; }
gateway="127.0.0.1:$(cat port)"
client=(--gateway="$gateway" --token_file=data/operator.token)
blob=$("$bin" upload "${client[@]}" sim/points.e57 | cut -f1 | head -n 1)
job=$("$bin" submit "${client[@]}" --kind=ingest --params="{\"blob_ids\": [\"$blob\"]}")
"$bin" watch "${client[@]}" "$job" >/dev/null
"$bin" fetch "${client[@]}" "$job" --out=ingest >/dev/null
survey=$(sed -n 's/.*"survey_id": "\([^"]*\)".*/\1/p' ingest/ingest.json)
# --survey files the results under the survey, where the CollisionService looks for f_g.
job=$("$bin" submit "${client[@]}" --kind=ground --survey="$survey" \
  --params="{\"survey_id\": \"$survey\"}")
"$bin" watch "${client[@]}" "$job" >/dev/null

# The plugins use the viewer's token: a designer's CAD seat needs no more.
token=$(awk '$1 == "viewer" {print $2}' data/tokens)
echo "$token" >viewer.token
cpp_out=$("$cpp" "$gateway" viewer.token "$survey" "$here/vehicle.json" "$here/path.json")
py_out=$(PYTHONPATH="$messages" /usr/bin/python3 "$here/cad_plugin_client.py" "$gateway" \
  viewer.token "$survey" "$here/vehicle.json" "$here/path.json")
echo "C++:    $cpp_out"
echo "Python: $py_out"
failed=0
[[ "$cpp_out" == "first collision at pose "* ]] || { echo "FAIL: C++ found no collision"; failed=1; }
[[ "$cpp_out" == "$py_out" ]] || { echo "FAIL: the clients disagree"; failed=1; }
if [[ $failed -eq 0 ]]; then echo "1 passed, 0 failed"; else echo "0 passed, 1 failed"; fi
exit $failed
