"""Shared by make_table.py and make_regressor_table.py: reading Google Benchmark JSON whose
benchmarks are named LIB/FUNCTION/DOF, and formatting times (standard library only)."""
import argparse
import json
import statistics
from collections import defaultdict

TO_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def fmt(ns):
    """ns below 10 us, us below 1 ms, ms above; '-' for missing."""
    if ns is None:
        return "-"
    if ns < 1e4:
        return f"{ns:,.0f}"
    if ns < 1e6:
        return f"{ns / 1e3:,.1f} us"
    return f"{ns / 1e6:,.2f} ms"


def load(path, stat, which):
    """(context, {(lib, function, dof): ns}). Uses the aggregate rows named `stat` when present,
    else the plain rows (their minimum for stat 'min', their mean otherwise)."""
    with open(path) as f:
        data = json.load(f)
    agg, plain = {}, defaultdict(list)
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            continue
        t = b[f"{which}_time"] * TO_NS[b.get("time_unit", "ns")]
        name = b.get("run_name", b["name"])
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == stat:
                agg[name] = t
        else:
            plain[name].append(t)
    times = {}
    for name, ts in plain.items():
        times[name] = min(ts) if stat == "min" else statistics.mean(ts)
    times.update(agg)
    res = {}
    for name, t in times.items():
        lib, fn, dof = name.split("/")
        res[(lib, fn, int(dof))] = t
    return data.get("context", {}), res


def parse_args_and_load():
    """The command line both table scripts take (json [--stat] [--time]) and its results:
    (args, context, {(lib, function, dof): ns}, sorted DOFs)."""
    ap = argparse.ArgumentParser()
    ap.add_argument("json")
    ap.add_argument("--stat", default="median", choices=["median", "mean", "min"])
    ap.add_argument("--time", default="cpu", choices=["cpu", "real"])
    a = ap.parse_args()
    ctx, r = load(a.json, a.stat, a.time)
    return a, ctx, r, sorted({d for (_, _, d) in r})
