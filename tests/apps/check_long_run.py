#!/usr/bin/env python3
"""Checks an `ardl demo` output folder of a long run with sensor noise: every run completed, no
NaN or Inf anywhere in the logs, tracking errors and parameter estimates bounded, and the
learned window no worse than the feedback-only one. Prints one line of figures per controller.

usage: check_long_run.py OUTPUT_FOLDER [--max-position-error RAD] [--max-parameter RATIO]
Exit status 1 with a message naming the run and the figure when a check fails."""
import argparse
import csv
import json
import math
import os
import sys


def fail(message):
    print("check_long_run: " + message, file=sys.stderr)
    sys.exit(1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("folder")
    ap.add_argument("--max-position-error", type=float, default=1.0,
                    help="bound on the largest position error of any joint in any phase [rad]")
    ap.add_argument("--max-parameter", type=float, default=100.0,
                    help="bound on |theta_hat_k| / max(1, max_k |theta_true_k|) over the whole log")
    a = ap.parse_args()
    summary = json.load(open(os.path.join(a.folder, "summary.json")))
    for run in summary["runs"]:
        name = run["name"]
        if run["status"] != "completed" or not run["completed"]:
            fail(f"{name}: status {run['status']}")
        phases = {p["name"]: p for p in run["phases"]}
        for p in phases.values():
            for key, value in p["all"].items():
                if not math.isfinite(value):
                    fail(f"{name}, {p['name']}: {key} = {value}")
            if p["all"]["max_position_error"] > a.max_position_error:
                fail(f"{name}, {p['name']}: max position error {p['all']['max_position_error']:.4g} rad "
                     f"> {a.max_position_error} rad")
        first, last = phases["feedback"], phases["frozen"]
        if last["all"]["rms_position_error"] > 1.05 * first["all"]["rms_position_error"]:
            fail(f"{name}: RMS position error of the frozen window "
                 f"{last['all']['rms_position_error']:.4g} rad above the feedback window's "
                 f"{first['all']['rms_position_error']:.4g} rad")
        # The log: every number finite; estimates within the bound.
        with open(os.path.join(a.folder, run["csv"])) as f:
            reader = csv.reader(f)
            header = next(reader)
            theta_columns = [i for i, h in enumerate(header) if h.startswith("theta_")]
            largest, rows = 0.0, 0
            for row in reader:
                rows += 1
                for i, x in enumerate(row):
                    if i == 1:  # the phase name
                        continue
                    v = float(x)
                    if not math.isfinite(v):
                        fail(f"{name}: {header[i]} = {x} at t = {row[0]}")
                for i in theta_columns:
                    largest = max(largest, abs(float(row[i])))
        with open(os.path.join(a.folder, run["parameters_csv"])) as f:
            truth = [abs(float(r["true_value"])) for r in csv.DictReader(f)]
        scale = max([1.0] + truth)
        if largest > a.max_parameter * scale:
            fail(f"{name}: an estimate reached {largest:.4g}, above {a.max_parameter} x {scale:.4g}")
        error = last.get("parameter_error")
        error_text = "-" if error is None else f"{error:.4g}"
        print(f"{name}: {rows} rows over {run['simulated_time']:.0f} s; RMS position error "
              f"feedback {first['all']['rms_position_error']:.4g} rad, frozen "
              f"{last['all']['rms_position_error']:.4g} rad, max {max(p['all']['max_position_error'] for p in phases.values()):.4g} rad; "
              f"largest estimate {largest:.4g}; parameter error {error_text}; "
              f"{run['timing']['real_time_factor']:.0f}x real time")


if __name__ == "__main__":
    main()
