#!/usr/bin/env bash
# Builds and runs the regressor benchmark (bench_regressors.cpp: ARDL regressors against RNEA,
# the naive 10 nb-RNEA regressor, zeroing Y and KDL on LWR IV chains, 7 to 203 DOF).
#
#   bench/run_regressors.sh [extra Google Benchmark flags]
#
# Environment: as bench/run_dynamics.sh
#   ARDL_BENCH_BUILD_DIR  build directory (default: <repo>/build-bench)
#   ARDL_BENCH_OUT        where results go (default: <build dir>/bench-results)
#   JOBS                  build parallelism (default: 1)
#   REPS                  --benchmark_repetitions (default: 5)
#   MIN_TIME              --benchmark_min_time in seconds (default: 0.25). ref/naive_regressor
#                         costs tens of ms per call at 203 DOF, so Google Benchmark runs only a
#                         few iterations of it; keep MIN_TIME small to keep the run short.
#   ARDL_BENCH_CPU        pin the run to this CPU with taskset (default: no pinning)
#   ARDL_BENCH_NO_BUILD   set to 1 to skip configure and build (binary already built)
# Outputs: regressors.json (Google Benchmark JSON), regressors.txt (console, aggregates only),
# regressors_table.md (bench/make_regressor_table.py, medians) and regressors_table_min.md
# (fastest repetition).
# bench_regressors checks Y theta == RNEA on every chain before timing and exits 2 otherwise.
set -euo pipefail
exec "$(dirname "${BASH_SOURCE[0]}")/run_benchmark.sh" bench_regressors regressors make_regressor_table.py regressors_table "$@"
