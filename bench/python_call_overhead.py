#!/usr/bin/env python3
"""Python call overhead of the module `ardl` on the LWR IV (7 DOF): inverse_dynamics, mass_matrix
and slotine_li_regressor called from Python against the same C++ calls in bench_dynamics and
bench_regressors, run by this script one after the other (same machine, same minute).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_call_overhead.py BENCH_BUILD_DIR

BENCH_BUILD_DIR: a build with -DARDL_BUILD_BENCHMARKS=ON (bench/bench_dynamics and
bench/bench_regressors in it). Prints a Markdown table: C++ ns, Python ns, overhead ns per call.
Python times are the fastest of 7 repeats of 20,000 calls cycling over 1,000 random states; C++
times are Google Benchmark's median of 3 repetitions (5,000 states cycled).
"""
import json
import pathlib
import subprocess
import sys
import time

import numpy as np

import ardl

bench = pathlib.Path(sys.argv[1]) / "bench"
models = pathlib.Path(__file__).resolve().parents[1] / "models"


def cpp_ns(binary, name):
    out = subprocess.run([str(bench / binary), f"--benchmark_filter=^{name}$", "--benchmark_repetitions=3",
                          "--benchmark_report_aggregates_only=true", "--benchmark_format=json"],
                         check=True, capture_output=True, text=True).stdout
    rows = [b for b in json.loads(out)["benchmarks"] if b.get("aggregate_name") == "median"]
    return rows[0]["real_time"] * {"ns": 1, "us": 1e3, "ms": 1e6}[rows[0]["time_unit"]]


def python_ns(call, states, repeats=7, calls=20000):
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter_ns()
        for k in range(calls):
            call(*states[k % len(states)])
        best = min(best, (time.perf_counter_ns() - start) / calls)
    return best


model = ardl.load_urdf(str(models / "kuka_lwr4.urdf"))
layout = ardl.ParameterLayout.inertial(model)
ws, rws = ardl.Workspace(model), ardl.Workspace(model, layout)
rng = np.random.default_rng(1)
states = [tuple(rng.uniform(-1, 1, (4, 7))) for _ in range(1000)]
cases = [
    ("inverse_dynamics", "bench_dynamics", "ARDL/inverse_dynamics/7",
     lambda q, qd, qdd, _: ardl.inverse_dynamics(model, ws, q, qd, qdd)),
    ("mass_matrix", "bench_dynamics", "ARDL/mass_matrix/7", lambda q, qd, qdd, _: ardl.mass_matrix(model, ws, q)),
    ("slotine_li_regressor", "bench_regressors", "ARDL/slotine_li_regressor/7",
     lambda q, qd, qd_r, qdd_r: ardl.slotine_li_regressor(model, rws, layout, q, qd, qd_r, qdd_r)),
]
print("| function (7 DOF) | C++ [ns] | Python [ns] | overhead [ns] |")
print("|---|---:|---:|---:|")
for name, binary, benchmark, call in cases:
    c = cpp_ns(binary, benchmark)
    p = python_ns(call, states)
    print(f"| {name} | {c:.0f} | {p:.0f} | {p - c:.0f} |")
