#!/usr/bin/env python3
"""Markdown tables from bench_dynamics' Google Benchmark JSON (standard library only).

    python3 bench/make_table.py dynamics.json [--stat median|mean|min] [--time cpu|real]

Uses the aggregate rows (--benchmark_repetitions with --benchmark_report_aggregates_only) when
present, else the plain rows (the minimum over them for --stat min, the mean otherwise).
Prints (1) ns per call for every function and size, ARDL vs KDL; (2) the targets at 7 and 203
DOF against the Pinocchio 3.7 context figures (measured elsewhere, not by this benchmark).
"""
import sys
from bench_results import fmt, parse_args_and_load

FUNCS = [
    ("inverse_dynamics", "inverse dynamics (RNEA)", "inverse_dynamics"),
    ("mass_matrix", "mass matrix (CRBA)", "mass_matrix"),
    ("coriolis_matrix", "Coriolis matrix C(q, qd)", None),
    ("coriolis_times_velocity", "C(q, qd) qd", "coriolis_times_velocity"),
    ("gravity_torques", "gravity g(q)", "gravity_torques"),
    ("forward_dynamics", "forward dynamics (ABA)", None),
]
KDL_NAME = {
    "inverse_dynamics": "ChainIdSolver_RNE",
    "mass_matrix": "JntToMass",
    "coriolis_times_velocity": "JntToCoriolis",
    "gravity_torques": "JntToGravity",
}
# Context, not measured by us: Pinocchio 3.7 (and Debian KDL) on this machine class, ns.
PINOCCHIO = {
    "inverse_dynamics": {7: 575, 203: 18600},
    "mass_matrix": {7: 433, 203: 44000},
    "coriolis_matrix": {7: 1230, 203: 136000},
    "gravity_torques": {7: 400, 203: 12500},
    "forward_dynamics": {7: 1150, 203: 36000},
}
KDL_CONTEXT = {"inverse_dynamics": {7: 1170, 203: 33000}, "mass_matrix": {7: 1640, 203: 231000}}
# Targets: ARDL time <= factor * Pinocchio; KDL time / ARDL time >= speedup.
PIN_FACTOR = {"inverse_dynamics": 1.0, "mass_matrix": 1.0, "coriolis_matrix": 0.5,
              "gravity_torques": 1.0, "forward_dynamics": 1.0}
KDL_SPEEDUP = {"inverse_dynamics": 2.0, "mass_matrix": 4.0, "coriolis_times_velocity": 2.0,
               "gravity_torques": 2.0}
def main():
    a, ctx, r, dofs = parse_args_and_load()
    out = sys.stdout
    out.write(f"Times: {a.stat} of the repetitions, {a.time} time, ns per call unless marked us. "
              f"Speed-up = KDL time / ARDL time.\n\n")
    out.write("| function | DOF | ARDL | ARDL-nocheck | KDL | KDL function | speed-up vs KDL |\n")
    out.write("|---|---:|---:|---:|---:|---|---:|\n")
    for fn, label, kdl_fn in FUNCS:
        for d in dofs:
            ardl = r.get(("ARDL", fn, d))
            nochk = r.get(("ARDL-nocheck", fn, d))
            kdl = r.get(("KDL", kdl_fn, d)) if kdl_fn else None
            sp = f"{kdl / ardl:.2f}x" if (kdl and ardl) else "-"
            out.write(f"| {label} | {d} | {fmt(ardl)} | {fmt(nochk)} | {fmt(kdl)} | "
                      f"{KDL_NAME.get(kdl_fn, '-') if kdl_fn else '-'} | {sp} |\n")
    out.write("\n")

    out.write("Targets. Pinocchio 3.7 figures are context measured elsewhere on this machine "
              "class, not by this benchmark; only 7 and 203 DOF are given.\n\n")
    out.write("| function | DOF | ARDL | Pinocchio 3.7 (context) | target vs Pinocchio | met | "
              "KDL speed-up (measured) | target vs KDL | met |\n")
    out.write("|---|---:|---:|---:|---:|:-:|---:|---:|:-:|\n")
    for fn, label, kdl_fn in FUNCS:
        for d in dofs:
            ardl = r.get(("ARDL", fn, d))
            if ardl is None:
                continue
            pin = PINOCCHIO.get(fn, {}).get(d)
            if pin is not None:
                lim = PIN_FACTOR[fn] * pin
                pin_t, pin_ok = f"<= {fmt(lim)}", ("yes" if ardl <= lim else "**no**")
            else:
                pin_t, pin_ok = "-", "-"
            kdl = r.get(("KDL", kdl_fn, d)) if kdl_fn else None
            if kdl is not None and fn in KDL_SPEEDUP:
                sp = kdl / ardl
                kdl_sp, kdl_t = f"{sp:.2f}x", f">= {KDL_SPEEDUP[fn]:.0f}x"
                kdl_ok = "yes" if sp >= KDL_SPEEDUP[fn] else "**no**"
            else:
                kdl_sp, kdl_t, kdl_ok = "-", "-", "-"
            if pin is None and kdl is None:
                continue
            out.write(f"| {label} | {d} | {fmt(ardl)} | {fmt(pin)} | {pin_t} | {pin_ok} | "
                      f"{kdl_sp} | {kdl_t} | {kdl_ok} |\n")
    out.write("\n")
    out.write("Debian KDL, context figures vs measured here (same machine class?):\n\n")
    out.write("| KDL function | DOF | context | measured |\n|---|---:|---:|---:|\n")
    for fn, per in KDL_CONTEXT.items():
        for d, ns in per.items():
            out.write(f"| {KDL_NAME[fn]} | {d} | {fmt(ns)} | {fmt(r.get(('KDL', fn, d)))} |\n")
    if ctx:
        out.write("\nRun context: " + ", ".join(
            f"{k}={ctx[k]}" for k in ("date", "host_name", "num_cpus", "mhz_per_cpu",
                                       "library_build_type", "chain_arms", "chain_junction",
                                       "states_per_chain") if k in ctx) + "\n")


if __name__ == "__main__":
    main()
