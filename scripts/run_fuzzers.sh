#!/usr/bin/env bash
# Runs each libFuzzer target of build-sanitize (scripts/run_sanitizer_tests.sh builds it) for
# SECONDS (default 60), seeded with the loader's test files and tests/fuzz/regressions. The grown
# corpus stays in build-sanitize/fuzz-corpus/<target>, crashes go to build-sanitize/fuzz-crashes/:
# keep each in tests/fuzz/regressions once fixed. Prints executions and coverage per target.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
if [ ! -x build-sanitize/tests/fuzz/fuzz_urdf ]; then
  echo "run_fuzzers.sh: build-sanitize/tests/fuzz/fuzz_urdf is missing: run scripts/run_sanitizer_tests.sh first" >&2
  exit 2
fi
mkdir -p build-sanitize/fuzz-crashes
for target in fuzz_urdf; do
  corpus="build-sanitize/fuzz-corpus/$target"
  mkdir -p "$corpus"
  echo "== $target: ${seconds} s"
  build-sanitize/tests/fuzz/$target -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix=build-sanitize/fuzz-crashes/ \
    "$corpus" tests/data tests/data/corpus tests/data/bad tests/fuzz/regressions 2>&1 |
    grep -E "^#[0-9]+[[:space:]]+(INITED|DONE)|stat::number_of_executed_units|stat::peak_rss|ERROR|SUMMARY|Test unit written" || true
  # libFuzzer's exit status is lost in the pipe: a crash leaves an artifact.
  if compgen -G "build-sanitize/fuzz-crashes/*" > /dev/null; then
    echo "run_fuzzers.sh: $target found crashes:" >&2
    ls -l build-sanitize/fuzz-crashes >&2
    exit 1
  fi
done
