#!/usr/bin/env bash
# Builds and runs the dynamics benchmark (ARDL vs KDL, and Pinocchio when its peer is built, on
# LWR IV chains, 7 to 203 DOF).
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
#   CMAKE_PREFIX_PATH     read by CMake's find_package: name the Pinocchio installation (e.g.
#                         /opt/peers/pinocchio, see README.md) to get the Pinocchio rows
# Outputs: dynamics.json (Google Benchmark JSON: every repetition and the aggregates),
# dynamics.txt (console, aggregates only), table.md (the Markdown tables of bench/README.md,
# medians) and table_min.md (the same with the fastest repetition), from make_table.py.
set -euo pipefail
exec "$(dirname "${BASH_SOURCE[0]}")/run_benchmark.sh" bench_dynamics dynamics make_table.py table "$@"
