#!/usr/bin/env bash
# Runs every libFuzzer target of a SCANFORGE_FUZZ build for a bounded time each (`make fuzz`).
# Crashes, leaks and hangs (over 10 s for one input) fail the run; their reproducers are left in
# BUILD_DIR/fuzz-artifacts/.
# Usage: tests/fuzz/run_fuzzers.sh BUILD_DIR [SECONDS_EACH]
set -euo pipefail
build="$1"
seconds="${2:-60}"
mkdir -p "$build/fuzz-artifacts"
failed=0
mapfile -t fuzzers < <(find "$build" -type f -name '*_fuzz' -perm -u+x | sort)
if [ ${#fuzzers[@]} -eq 0 ]; then
  echo "run_fuzzers: no *_fuzz binaries under $build (configure with -DSCANFORGE_FUZZ=ON)" >&2
  exit 1
fi
for fuzzer in "${fuzzers[@]}"; do
  name=$(basename "$fuzzer")
  corpus="$build/fuzz-corpus/$name"
  mkdir -p "$corpus"
  echo "== $name for ${seconds}s"
  if ! "$fuzzer" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$build/fuzz-artifacts/$name-" -print_final_stats=1 2>"$build/$name.log"; then
    echo "FAIL: $name (see $build/$name.log)" >&2
    tail -30 "$build/$name.log" >&2
    failed=1
  else
    grep -E "stat::number_of_executed_units|Done" "$build/$name.log" | tail -2
  fi
done
exit $failed
