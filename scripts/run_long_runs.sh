#!/usr/bin/env bash
# Long runs of the rigid-body controllers of `ardl demo` (the semi-parametric ones drift on the
# wrist with this noise: docs/semi_parametric.md, "Limits") on the bundled LWR IV with sensor noise (default
# one hour of simulated time: feedback only for the first 16 s, learning until 16 s before the
# end, then frozen), checked by tests/apps/check_long_run.py (no NaN, errors and estimates
# bounded), with the peak memory of the whole run. The tests run a 60 s version (long_run_60s).
#   usage: scripts/run_long_runs.sh [SECONDS] [OUTPUT_FOLDER]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-3600}"
out="${2:-build/long_run_${seconds}s}"
cmake --build build --target ardl_cli -j "$(nproc)" > /dev/null
learning_end=$(python3 -c "print(max(16.0, $seconds - 16))")
/usr/bin/time -f "peak memory %M KiB, %e s wall" build/apps/ardl/ardl demo -q --no-plots \
  -c feedback,computed_torque,direct_adaptive,composite_adaptive \
  --end "$seconds" --feedback-end 16 --learning-end "$learning_end" --log-rate 10 \
  --q-noise 1e-4 --qd-noise 1e-3 --tau-noise 0.05 --seed 7 -o "$out"
/usr/bin/python3 tests/apps/check_long_run.py "$out"
