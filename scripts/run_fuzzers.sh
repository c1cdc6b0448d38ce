#!/usr/bin/env bash
# Runs each libFuzzer target of build-sanitize (scripts/run_sanitizer_tests.sh builds it) for
# SECONDS (default 40), seed ARDL_FUZZ_SEED (default 1, 0: random): fuzz_urdf seeded with the
# loader's test files and tests/fuzz/regressions, fuzz_command_line with tests/fuzz/command_line,
# fuzz_trajectory_csv (the CSV reader of `ardl identify`) with tests/fuzz/trajectory_csv. The grown corpus stays in
# build-sanitize/fuzz-corpus/<target>, crashes go to build-sanitize/fuzz-crashes/<target>/: keep
# each in the target's seed folder once fixed. Prints executions and coverage per target.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-40}"
# A fixed seed makes a run reproducible (the same commit explores the same inputs in the same
# order: CI's short run finds the same things every time); ARDL_FUZZ_SEED=0 draws a random one,
# as long runs should.
seed="${ARDL_FUZZ_SEED:-1}"

seeds() {
  case "$1" in
    fuzz_urdf) echo "tests/data tests/data/corpus tests/data/bad tests/fuzz/regressions" ;;
    fuzz_command_line) echo "tests/fuzz/command_line" ;;
    fuzz_trajectory_csv) echo "tests/fuzz/trajectory_csv" ;;
  esac
}

for target in fuzz_urdf fuzz_command_line fuzz_trajectory_csv; do
  binary="build-sanitize/tests/fuzz/$target"
  if [ ! -x "$binary" ]; then
    echo "run_fuzzers.sh: $binary is missing: run scripts/run_sanitizer_tests.sh first" >&2
    exit 2
  fi
  corpus="build-sanitize/fuzz-corpus/$target"
  crashes="build-sanitize/fuzz-crashes/$target"
  mkdir -p "$corpus" "$crashes"
  echo "== $target: ${seconds} s"
  # shellcheck disable=SC2046 # seed folders are split on purpose
  "$binary" -max_total_time="$seconds" -seed="$seed" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$crashes/" "$corpus" $(seeds "$target") 2>&1 |
    grep -E "^#[0-9]+[[:space:]]+(INITED|DONE)|stat::number_of_executed_units|stat::peak_rss|ERROR|SUMMARY|Test unit written" || true
  # libFuzzer's exit status is lost in the pipe: a crash leaves an artifact.
  if compgen -G "$crashes/*" > /dev/null; then
    echo "run_fuzzers.sh: $target found crashes:" >&2
    ls -l "$crashes" >&2
    exit 1
  fi
done
