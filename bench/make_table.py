#!/usr/bin/env python3
"""Markdown tables from bench_dynamics' Google Benchmark JSON (standard library only).

    python3 bench/make_table.py dynamics.json [--stat median|mean|min] [--time cpu|real]

Uses the aggregate rows (--benchmark_repetitions with --benchmark_report_aggregates_only) when
present, else the plain rows (the minimum over them for --stat min, the mean otherwise).
Prints (1) ns per call for every function and size, ARDL vs KDL and Pinocchio; (2) Pinocchio's
two conventions for crba and aba; (3) the targets against Pinocchio and KDL.

Pinocchio figures come from the Pinocchio rows of the same run (the Pinocchio peer, see
pinocchio_peer.cmake); where crba and aba were timed in both conventions, the faster one of each
size is Pinocchio's figure. Only when the JSON has no Pinocchio row (peer not built) do the
targets fall back to the context figures below, marked as such.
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
    ("inverse_dynamics_derivatives", "d tau / dq, d tau / dqd (RNEA derivatives)", None),
]
KDL_NAME = {
    "inverse_dynamics": "ChainIdSolver_RNE",
    "mass_matrix": "JntToMass",
    "coriolis_times_velocity": "JntToCoriolis",
    "gravity_torques": "JntToGravity",
}
PIN_NAME = {
    "inverse_dynamics": "rnea",
    "mass_matrix": "crba",
    "coriolis_matrix": "computeCoriolisMatrix",
    "gravity_torques": "computeGeneralizedGravity",
    "forward_dynamics": "aba",
    "inverse_dynamics_derivatives": "computeRNEADerivatives",
}
# Pinocchio's conventions: LIB "Pinocchio" is the default (Convention::LOCAL for crba and aba),
# "Pinocchio-world" Convention::WORLD.
PIN_LIBS = [("Pinocchio", "LOCAL"), ("Pinocchio-world", "WORLD")]
# Context, not measured by us: Pinocchio 3.7 (and Debian KDL) on the AMD EPYC VM class of the
# earlier runs (bench/README.md), ns. The Pinocchio ones are used only when the run has no
# Pinocchio rows.
PINOCCHIO_CONTEXT = {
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
def pinocchio_best(r, fn, d):
    """(ns, convention) of the fastest Pinocchio convention timed for fn at d, or (None, None)."""
    timed = [(r[(lib, fn, d)], conv) for lib, conv in PIN_LIBS if (lib, fn, d) in r]
    return min(timed) if timed else (None, None)


def main():
    a, ctx, r, dofs = parse_args_and_load()
    out = sys.stdout
    measured_pin = any(lib.startswith("Pinocchio") for (lib, _, _) in r)
    pin_version = ctx.get("pinocchio", "3.7").split(" ")[0] if ctx else "3.7"
    out.write(f"Times: {a.stat} of the repetitions, {a.time} time, ns per call unless marked us. "
              f"Speed-up = KDL time / ARDL time.")
    if measured_pin:
        out.write(f" Pinocchio {pin_version}: measured in the same run (for crba and aba the "
                  f"faster of its two conventions, named); Pinocchio / ARDL > 1: ARDL is faster.")
    else:
        out.write(" No Pinocchio rows in this run (peer not built).")
    out.write("\n\n")
    out.write("| function | DOF | ARDL | ARDL-nocheck | KDL | KDL function | speed-up vs KDL |" +
              (" Pinocchio | Pinocchio function | Pinocchio / ARDL |" if measured_pin else "") +
              "\n|---|---:|---:|---:|---:|---|---:|" + ("---:|---|---:|" if measured_pin else "") +
              "\n")
    for fn, label, kdl_fn in FUNCS:
        for d in dofs:
            ardl = r.get(("ARDL", fn, d))
            nochk = r.get(("ARDL-nocheck", fn, d))
            kdl = r.get(("KDL", kdl_fn, d)) if kdl_fn else None
            sp = f"{kdl / ardl:.2f}x" if (kdl and ardl) else "-"
            pin, conv = pinocchio_best(r, fn, d)
            pin_fn = PIN_NAME.get(fn, "-") if pin else "-"
            if pin and fn in ("mass_matrix", "forward_dynamics"):
                pin_fn += f" ({conv})"
            pr = f"{pin / ardl:.2f}" if (pin and ardl) else "-"
            out.write(f"| {label} | {d} | {fmt(ardl)} | {fmt(nochk)} | {fmt(kdl)} | "
                      f"{KDL_NAME.get(kdl_fn, '-') if kdl_fn else '-'} | {sp} |" +
                      (f" {fmt(pin)} | {pin_fn} | {pr} |" if measured_pin else "") + "\n")
    out.write("\n")

    if any((lib, fn, d) in r for lib, _ in PIN_LIBS for fn in ("mass_matrix", "forward_dynamics")
           for d in dofs):
        out.write("Pinocchio's conventions (pinocchio::Convention; LOCAL is the default):\n\n")
        out.write("| function | DOF | ARDL | Pinocchio LOCAL | Pinocchio WORLD | LOCAL / ARDL | "
                  "WORLD / ARDL |\n|---|---:|---:|---:|---:|---:|---:|\n")
        for fn, label, _ in FUNCS:
            if fn not in ("mass_matrix", "forward_dynamics"):
                continue
            for d in dofs:
                ardl = r.get(("ARDL", fn, d))
                loc, wor = r.get(("Pinocchio", fn, d)), r.get(("Pinocchio-world", fn, d))
                if loc is None and wor is None:
                    continue
                ratio = lambda t: f"{t / ardl:.2f}" if (t and ardl) else "-"
                out.write(f"| {PIN_NAME[fn]} | {d} | {fmt(ardl)} | {fmt(loc)} | {fmt(wor)} | "
                          f"{ratio(loc)} | {ratio(wor)} |\n")
        out.write("\n")

    if measured_pin:
        out.write("Targets, against Pinocchio and KDL as measured in this run.\n\n")
        pin_head = "Pinocchio (measured)"
    else:
        out.write("Targets. This run has no Pinocchio rows (peer not built): the Pinocchio 3.7 "
                  "figures are **context**, measured elsewhere (AMD EPYC VM class), not by "
                  "this benchmark; only 7 and 203 DOF are given.\n\n")
        pin_head = "Pinocchio 3.7 (context)"
    out.write(f"| function | DOF | ARDL | {pin_head} | target vs Pinocchio | met | "
              "KDL speed-up (measured) | target vs KDL | met |\n")
    out.write("|---|---:|---:|---:|---:|:-:|---:|---:|:-:|\n")
    for fn, label, kdl_fn in FUNCS:
        for d in dofs:
            ardl = r.get(("ARDL", fn, d))
            if ardl is None:
                continue
            if measured_pin:
                pin = pinocchio_best(r, fn, d)[0] if fn in PIN_FACTOR else None
            else:
                pin = PINOCCHIO_CONTEXT.get(fn, {}).get(d)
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
    out.write("Debian KDL, context figures (measured elsewhere, AMD EPYC VM class) vs measured "
              "here:\n\n")
    out.write("| KDL function | DOF | context | measured |\n|---|---:|---:|---:|\n")
    for fn, per in KDL_CONTEXT.items():
        for d, ns in per.items():
            out.write(f"| {KDL_NAME[fn]} | {d} | {fmt(ns)} | {fmt(r.get(('KDL', fn, d)))} |\n")
    if ctx:
        out.write("\nRun context: " + ", ".join(
            f"{k}={ctx[k]}" for k in ("date", "host_name", "num_cpus", "mhz_per_cpu",
                                       "library_build_type", "chain_arms", "chain_junction",
                                       "states_per_chain", "pinocchio") if k in ctx) + "\n")


if __name__ == "__main__":
    main()
