#!/usr/bin/env bash
# The scanforge demo (`make demo`): starts the embedded server, uploads sample files, runs a job
# over them, fetches its deliverables and stops the server. Until ingest/ground land, the demo
# runs the pipeline end to end on the checksum job: upload -> submit -> watch -> fetch.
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
rm -f "$port_file"

echo "== starting scanforge serve (log: $log)"
"$cli" serve --data_dir="$data" --listen=127.0.0.1:0 --port_file="$port_file" >"$log" 2>&1 &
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

echo "== uploading sample files from $input"
head -c 5000000 /dev/urandom >"$input/sample.bin"
if [[ -f README.md ]]; then cp README.md "$input/"; fi
"$cli" upload "${client[@]}" "$input"/* | tee "$data/demo-uploads.tsv"

echo "== submitting a checksum job over them"
blob_ids=$(cut -f1 "$data/demo-uploads.tsv" | sed 's/.*/"&"/' | paste -sd, -)
job_id=$("$cli" submit "${client[@]}" --kind=checksum --params="{\"blob_ids\": [$blob_ids]}")
echo "job $job_id"
# Watched as a separate step (rather than submit --watch) so that the id can be captured while
# the progress bar still draws on the terminal.
"$cli" watch "${client[@]}" "$job_id"

out="$data/deliverables/$job_id"
echo "== fetching the deliverables into $out"
"$cli" fetch "${client[@]}" "$job_id" --out="$out"
echo "== $out/checksum.json"
cat "$out/checksum.json"

echo "== stopping the server"
trap - EXIT
kill -TERM "$server"
wait "$server"
echo "== done: deliverables in $out"
