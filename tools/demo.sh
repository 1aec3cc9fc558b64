#!/usr/bin/env bash
# The scanforge demo (`make demo`): starts the embedded server, simulates a small warehouse
# survey (E57), uploads it, ingests it into a tiled survey, runs the ground job on it, fetches
# the ground-analysis deliverables and stops the server.
#
# Usage: tools/demo.sh BUILD_DIR   (data in ./scanforge-data, kept between runs)
set -euo pipefail

if [[ $# -ne 1 ]]; then
  echo "usage: $0 BUILD_DIR" >&2
  exit 2
fi
cli="$1/tools/cli/scanforge"
if [[ ! -x "$cli" ]]; then
  echo "demo: no $cli; build first (make build)" >&2
  exit 1
fi

data=./scanforge-data
input="$data/demo-input"
port_file="$data/demo.port"
log="$data/demo-serve.log"
mkdir -p "$input"
rm -f "$port_file" "$data/demo.http_port"

echo "== starting scanforge serve (log: $log)"
"$cli" serve --data_dir="$data" --listen=127.0.0.1:0 --port_file="$port_file" \
  --http_listen=127.0.0.1:0 --http_port_file="$data/demo.http_port" >"$log" 2>&1 &
server=$!
# On any failure, stop the server too; its log usually says why.
on_exit() {
  local status=$?
  if kill -0 "$server" 2>/dev/null; then
    kill -TERM "$server"
    wait "$server" || true
  fi
  if [[ $status -ne 0 ]]; then
    echo "demo: failed; the server's log:" >&2
    tail -n 20 "$log" >&2 || true
  fi
  exit "$status"
}
trap on_exit EXIT

for _ in $(seq 100); do
  [[ -s "$port_file" ]] && break
  if ! kill -0 "$server" 2>/dev/null; then
    echo "demo: the server exited" >&2
    exit 1
  fi
  sleep 0.1
done
if [[ ! -s "$port_file" ]]; then
  echo "demo: the server wrote no port within 10 s" >&2
  exit 1
fi
# serve creates the tokens on first run; the operator's may upload and submit.
client=(--gateway="127.0.0.1:$(cat "$port_file")" --token_file="$data/operator.token")
"$cli" health --gateway="127.0.0.1:$(cat "$port_file")"
echo "== dashboard: http://127.0.0.1:$(cat "$data/demo.http_port")/ (sign in with $data/operator.token)"

echo "== simulating a 16 x 12 m warehouse survey into $input"
"$cli" simulate --out="$input/sim" --hall=16x12 --station_spacing=6 --step_mrad=5 --format=e57
"$cli" upload "${client[@]}" "$input/sim/points.e57" | tee "$data/demo-uploads.tsv"
blob_id=$(cut -f1 "$data/demo-uploads.tsv" | head -n 1)

echo "== ingesting it"
ingest_job=$("$cli" submit "${client[@]}" --kind=ingest --params="{\"blob_ids\": [\"$blob_id\"]}")
# Watched as a separate step (rather than submit --watch) so that the id can be captured while
# the progress bar still draws on the terminal.
"$cli" watch "${client[@]}" "$ingest_job"
"$cli" fetch "${client[@]}" "$ingest_job" --out="$data/deliverables/$ingest_job"
survey_id=$(sed -n 's/.*"survey_id": "\([^"]*\)".*/\1/p' "$data/deliverables/$ingest_job/ingest.json")
echo "survey $survey_id"

echo "== segmenting its floor (job kind ground, defaults: lengths from the point spacing, ramps as floor; DIN 18202 row 3 flatness)"
job_id=$("$cli" submit "${client[@]}" --kind=ground \
  --params="{\"survey_id\": \"$survey_id\", \"flatness_preset\": \"din18202-row3\"}")
"$cli" watch "${client[@]}" "$job_id"

out="$data/deliverables/$job_id"
echo "== fetching the deliverables into $out"
"$cli" fetch "${client[@]}" "$job_id" --out="$out"
ls -l "$out"
echo "== summary from $out/ground.json"
grep -E '^ "(survey_points|ground_points|seconds|points_per_second|flatness_pass)"' "$out/ground.json"

echo "== stopping the server"
trap - EXIT
kill -TERM "$server"
wait "$server"
echo "== done: deliverables in $out"
