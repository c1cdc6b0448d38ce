#!/usr/bin/env bash
# Builds and runs one benchmark binary and writes its tables; used by run_dynamics.sh and
# run_regressors.sh.
#
#   bench/run_benchmark.sh TARGET RESULT_NAME TABLE_SCRIPT TABLE_NAME [Google Benchmark flags]
#
# Environment:
#   ARDL_BENCH_BUILD_DIR  build directory (default: <repo>/build-bench)
#   ARDL_BENCH_OUT        where results go (default: <build dir>/bench-results)
#   JOBS                  build parallelism (default: 1)
#   REPS                  --benchmark_repetitions (default: 5)
#   MIN_TIME              --benchmark_min_time in seconds (default: 0.25)
#   ARDL_BENCH_CPU        pin the run to this CPU with taskset (default: no pinning)
#   ARDL_BENCH_NO_BUILD   set to 1 to skip configure and build (binary already built)
#   CMAKE_PREFIX_PATH     read by CMake's find_package: name the Pinocchio installation (e.g.
#                         /opt/peers/pinocchio, see README.md) to get the Pinocchio rows
# Outputs: RESULT_NAME.json (every repetition and the aggregates), RESULT_NAME.txt (console,
# aggregates only), TABLE_NAME.md (medians) and TABLE_NAME_min.md (fastest repetition).
set -euo pipefail
target=$1 result=$2 table_script=$3 table=$4
shift 4
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ARDL_BENCH_BUILD_DIR:-$root/build-bench}
out=${ARDL_BENCH_OUT:-$build/bench-results}
jobs=${JOBS:-1}
reps=${REPS:-5}
min_time=${MIN_TIME:-0.25}

if [[ "${ARDL_BENCH_NO_BUILD:-0}" != 1 ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DARDL_NATIVE=ON \
    -DARDL_BUILD_BENCHMARKS=ON -DARDL_BUILD_TESTS=OFF -DARDL_BUILD_APPS=OFF
  cmake --build "$build" --target "$target" -j "$jobs"
fi

mkdir -p "$out"
pin=()
if [[ -n "${ARDL_BENCH_CPU:-}" ]]; then pin=(taskset -c "$ARDL_BENCH_CPU"); fi
# Interleaved repetitions spread slow phases of a noisy, shared machine over all benchmarks;
# the tables use the median of the repetitions.
"${pin[@]}" "$build/bench/$target" \
  --benchmark_repetitions="$reps" \
  --benchmark_min_time="$min_time" \
  --benchmark_enable_random_interleaving=true \
  --benchmark_display_aggregates_only=true \
  --benchmark_out="$out/$result.json" --benchmark_out_format=json \
  "$@" | tee "$out/$result.txt"

python3 "$root/bench/$table_script" "$out/$result.json" > "$out/$table.md"
python3 "$root/bench/$table_script" --stat min "$out/$result.json" > "$out/${table}_min.md"
echo "results: $out/$result.json, $out/$result.txt, $out/$table.md (medians), $out/${table}_min.md"
