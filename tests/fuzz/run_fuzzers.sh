#!/usr/bin/env bash
# Runs each fuzzer of a SHADERGRADE_FUZZ build for a bounded time (`make fuzz`).
#   tests/fuzz/run_fuzzers.sh BUILD_DIR SECONDS JOBS NAME...
# JOBS fuzzers run at once, each on one core, so that CI spends
# SECONDS x NAMEs / JOBS of its time here. New inputs go to
# BUILD_DIR/fuzz-corpus/<name>/; the committed seeds (corpus/<name>/) and
# regression cases (regressions/<name>/) are read, never written. A crash, a
# sanitizer report, a leak or an input slower than FUZZ_UNIT_TIMEOUT seconds
# fails the run and leaves the input in BUILD_DIR/fuzz-findings/; once fixed,
# it belongs in regressions/<name>/.
set -uo pipefail
build=$1 seconds=$2 jobs=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
findings=$build/fuzz-findings
mkdir -p "$findings"
unit_timeout=${FUZZ_UNIT_TIMEOUT:-25}

# Runs one fuzzer; its log is BUILD_DIR/fuzz-<name>.log, and its line of the
# summary BUILD_DIR/fuzz-<name>.result.
run_one() {
  local name=$1 corpus=$build/fuzz-corpus/$1 log=$build/fuzz-$1.log
  mkdir -p "$corpus"
  "$build/fuzz/${name}_fuzz" -max_total_time="$seconds" -timeout="$unit_timeout" \
    -print_final_stats=1 -artifact_prefix="$findings/$name-" \
    "$corpus" "$here/corpus/$name" "$here/regressions/$name" >"$log" 2>&1
  local rc=$?
  local runs secs
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  secs=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log")
  if [[ $rc -eq 0 ]]; then
    echo "$name: ${runs:-?} executions in ${secs:-?} s, no finding" >"$build/fuzz-$name.result"
  else
    echo "$name: FAILED (exit $rc), see $log" >"$build/fuzz-$name.result"
    grep -E '^(==[0-9]+==ERROR|SUMMARY|.*runtime error|artifact_prefix|Test unit written)' \
      "$log" | head -n 20
  fi
  return $rc
}

running=0
for name in "$@"; do
  if ((running >= jobs)); then
    wait -n
    ((running--))
  fi
  echo "fuzz: $name for ${seconds}s (log: $build/fuzz-$name.log)"
  run_one "$name" &
  ((running++))
done
wait

echo
failed=0
for name in "$@"; do
  echo "fuzz: $(cat "$build/fuzz-$name.result")"
  grep -q FAILED "$build/fuzz-$name.result" && failed=1
done
if ((failed)); then
  echo "fuzz: the inputs of the findings are in $findings/" >&2
  exit 1
fi
exit 0
