#!/usr/bin/env bash
# Builds and runs the dynamics benchmark (ARDL vs KDL on LWR IV chains, 7 to 203 DOF).
#
#   bench/run_dynamics.sh [extra Google Benchmark flags]
#
# Environment:
#   ARDL_BENCH_BUILD_DIR  build directory (default: <repo>/build-bench)
#   ARDL_BENCH_OUT        where results go (default: <build dir>/bench-results)
#   JOBS                  build parallelism (default: 1)
#   REPS                  --benchmark_repetitions (default: 5)
#   MIN_TIME              --benchmark_min_time in seconds (default: 0.25)
#   ARDL_BENCH_CPU        pin the run to this CPU with taskset (default: no pinning)
#   ARDL_BENCH_NO_BUILD   set to 1 to skip configure and build (binary already built)
# Outputs: dynamics.json (Google Benchmark JSON: every repetition and the aggregates),
# dynamics.txt (console, aggregates only), table.md (the Markdown tables of bench/README.md,
# medians) and table_min.md (the same with the fastest repetition), from make_table.py.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ARDL_BENCH_BUILD_DIR:-$root/build-bench}
out=${ARDL_BENCH_OUT:-$build/bench-results}
jobs=${JOBS:-1}
reps=${REPS:-5}
min_time=${MIN_TIME:-0.25}

if [[ "${ARDL_BENCH_NO_BUILD:-0}" != 1 ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DARDL_NATIVE=ON \
    -DARDL_BUILD_BENCHMARKS=ON -DARDL_BUILD_TESTS=OFF -DARDL_BUILD_APPS=OFF
  cmake --build "$build" --target bench_dynamics -j "$jobs"
fi

mkdir -p "$out"
pin=()
if [[ -n "${ARDL_BENCH_CPU:-}" ]]; then pin=(taskset -c "$ARDL_BENCH_CPU"); fi
# Interleaved repetitions spread slow phases of a noisy, shared machine over all benchmarks;
# the tables use the median of the repetitions.
"${pin[@]}" "$build/bench/bench_dynamics" \
  --benchmark_repetitions="$reps" \
  --benchmark_min_time="$min_time" \
  --benchmark_enable_random_interleaving=true \
  --benchmark_display_aggregates_only=true \
  --benchmark_out="$out/dynamics.json" --benchmark_out_format=json \
  "$@" | tee "$out/dynamics.txt"

python3 "$root/bench/make_table.py" "$out/dynamics.json" > "$out/table.md"
python3 "$root/bench/make_table.py" --stat min "$out/dynamics.json" > "$out/table_min.md"
echo "results: $out/dynamics.json, $out/dynamics.txt, $out/table.md (medians), $out/table_min.md"
