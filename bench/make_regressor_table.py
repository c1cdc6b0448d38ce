#!/usr/bin/env python3
"""Markdown tables from bench_regressors' Google Benchmark JSON (standard library only).

    python3 bench/make_regressor_table.py regressors.json [--stat median|mean|min] [--time cpu|real]

Uses the aggregate rows (--benchmark_repetitions) when present, else the plain rows (the minimum
over them for --stat min, the mean otherwise). Prints (1) ns per call for every function and size;
(2) ratios between them; (3) the growth exponent of the standard regressor (and of its
references); (4) the targets, met or not, and Pinocchio's computeJointTorqueRegressor against
ours. Pinocchio figures come from the Pinocchio rows of the same run (the Pinocchio peer, see
pinocchio_peer.cmake); only when the JSON has none (peer not built) does (4) fall back to the
Pinocchio 3.7 context figures below, marked as context.
"""
import math
import statistics
import sys
from bench_results import fmt, parse_args_and_load

FUNCS = [
    ("ARDL", "inverse_dynamics_regressor", "standard regressor Y(q, qd, qdd), into ws.Y()"),
    ("ARDL", "inverse_dynamics_regressor_into", "standard regressor, into a caller's matrix"),
    ("ARDL", "slotine_li_regressor", "Slotine-Li regressor Y(q, qd, qd_r, qdd_r)"),
    ("ARDL", "regressor_times", "Y theta (O(n), no Y)"),
    ("ARDL", "regressor_transpose_times", "Y^T s (O(n), no Y)"),
    ("ARDL", "slotine_li_transpose_times", "Y_SL^T s (O(n), no Y)"),
    ("ARDL", "filtered_regressor_update", "filtered regressor W_k update"),
    ("ARDL", "base_reduction", "base reduction Y E_b"),
    ("ref", "inverse_dynamics", "ref: ARDL inverse dynamics (RNEA)"),
    ("ref", "naive_regressor", "ref: naive Y (10 nb RNEA calls)"),
    ("ref", "zero_matrix", "ref: setZero() of nv x 10 nb"),
    ("KDL", "inverse_dynamics", "KDL ChainIdSolver_RNE"),
    ("Pinocchio", "inverse_dynamics_regressor", "Pinocchio computeJointTorqueRegressor"),
    ("Pinocchio", "inverse_dynamics", "Pinocchio rnea"),
]
Y = ("ARDL", "inverse_dynamics_regressor")
Y_INTO = ("ARDL", "inverse_dynamics_regressor_into")
SL = ("ARDL", "slotine_li_regressor")
ID = ("ref", "inverse_dynamics")
ZERO = ("ref", "zero_matrix")
NAIVE = ("ref", "naive_regressor")
KDL = ("KDL", "inverse_dynamics")
PIN_Y = ("Pinocchio", "inverse_dynamics_regressor")
PIN_ID = ("Pinocchio", "inverse_dynamics")
PRODUCTS = [("ARDL", "regressor_times"), ("ARDL", "regressor_transpose_times"),
            ("ARDL", "slotine_li_transpose_times")]
RATIOS = [
    ("Y / zero_matrix", Y, ZERO),
    ("Y_into / zero_matrix", Y_INTO, ZERO),
    ("Y / ref ID", Y, ID),
    ("SL / Y", SL, Y),
    ("Y theta / ref ID", PRODUCTS[0], ID),
    ("Y^T s / ref ID", PRODUCTS[1], ID),
    ("Y_SL^T s / ref ID", PRODUCTS[2], ID),
    ("Y / KDL ID", Y, KDL),
    ("naive / Y", NAIVE, Y),
    ("Pinocchio Y / Y", PIN_Y, Y),
    ("Pinocchio Y / Pinocchio rnea", PIN_Y, PIN_ID),
    ("Pinocchio rnea / ref ID", PIN_ID, ID),
]
# Context, not measured by us: Pinocchio 3.7 computeJointTorqueRegressor, zeroing and Debian KDL
# on the AMD EPYC VM class of the earlier runs (bench/README.md), ns. The Pinocchio ones are used
# only when the run has no Pinocchio rows.
PIN_REGRESSOR = {7: 1280, 203: 735000}
PIN_GROWTH = 1.9
ZERO_CONTEXT = {7: 33, 203: 31000}
KDL_ID_CONTEXT = {7: 1170}
PAPER_SPEEDUP_AT_200 = 10.0
# Targets.
Y_MAX_7 = 320.0           # ns, standard regressor at 7 DOF
Y_OVER_KDL_7 = 0.3        # about 0.3x KDL ID at 7 DOF, same run
Y_OVER_ZERO_203 = 1.6     # standard regressor / zeroing at 203 DOF
SL_OVER_Y = 1.3           # every size
PRODUCT_OVER_ID = 2.0     # every size
def slope(points):
    """Least-squares slope of log t against log n."""
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = statistics.mean(xs), statistics.mean(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else None


def ok(cond):
    return "met" if cond else "**not met**"


def main():
    a, ctx, r, dofs = parse_args_and_load()
    get = lambda key, d: r.get((key[0], key[1], d))
    out = sys.stdout
    measured_pin = any(get(PIN_Y, d) for d in dofs)

    out.write(f"Times: {a.stat} of the repetitions, {a.time} time, ns per call unless marked "
              f"us or ms. Measured by this benchmark.\n\n")
    out.write("| function | " + " | ".join(f"{d} DOF" for d in dofs) + " |\n")
    out.write("|---|" + "---:|" * len(dofs) + "\n")
    for lib, fn, label in FUNCS:
        if lib == "Pinocchio" and not any(r.get((lib, fn, d)) for d in dofs):
            continue  # peer not built
        out.write(f"| {label} | " + " | ".join(fmt(r.get((lib, fn, d))) for d in dofs) + " |\n")
    out.write("\n")

    out.write("Ratios (time / time, same run):\n\n")
    out.write("| ratio | " + " | ".join(f"{d}" for d in dofs) + " |\n")
    out.write("|---|" + "---:|" * len(dofs) + "\n")
    for label, num, den in RATIOS:
        if not any(get(num, d) and get(den, d) for d in dofs):
            continue
        cells = []
        for d in dofs:
            n_, d_ = get(num, d), get(den, d)
            cells.append(f"{n_ / d_:.2f}" if (n_ and d_) else "-")
        out.write(f"| {label} | " + " | ".join(cells) + " |\n")
    out.write("\n")

    out.write("Growth exponent k in t ~ n^k (least squares of log t vs log n over all sizes; "
              "and two-point between 105 and 203 DOF):\n\n")
    out.write("| function | k, all sizes | k, 105 -> 203 |\n|---|---:|---:|\n")
    growth = {}
    for key, label in [(Y, "standard regressor"), (SL, "Slotine-Li regressor"),
                       (ZERO, "setZero() nv x 10 nb"), (ID, "ARDL inverse dynamics"),
                       (NAIVE, "naive regressor"), (KDL, "KDL inverse dynamics"),
                       (PIN_Y, "Pinocchio computeJointTorqueRegressor (measured)"),
                       (PIN_ID, "Pinocchio rnea (measured)")]:
        pts = [(d, get(key, d)) for d in dofs if get(key, d)]
        if not pts:
            continue
        k_all = slope(pts) if len(pts) >= 2 else None
        t105, t203 = get(key, 105), get(key, 203)
        k_hi = math.log(t203 / t105) / math.log(203 / 105) if (t105 and t203) else None
        growth[key] = (k_all, k_hi)
        out.write(f"| {label} | {'-' if k_all is None else f'{k_all:.2f}'} | "
                  f"{'-' if k_hi is None else f'{k_hi:.2f}'} |\n")
    if not measured_pin:
        out.write(f"| Pinocchio 3.7 computeJointTorqueRegressor (**context**) | {PIN_GROWTH} | - |\n")
    out.write("\n")

    out.write("Targets (measured here):\n\n")
    y7, kdl7 = get(Y, 7), get(KDL, 7)
    if y7 is not None:
        out.write(f"- standard regressor <= {Y_MAX_7:.0f} ns at 7 DOF: {fmt(y7)} ns: "
                  f"{ok(y7 <= Y_MAX_7)}\n")
    if y7 and kdl7:
        out.write(f"- standard regressor about {Y_OVER_KDL_7}x KDL ID at 7 DOF (same run): "
                  f"{y7 / kdl7:.2f}x (KDL {fmt(kdl7)} ns): {ok(y7 / kdl7 <= Y_OVER_KDL_7)}\n")
    y203, z203 = get(Y, 203), get(ZERO, 203)
    if y203 and z203:
        out.write(f"- standard regressor <= {Y_OVER_ZERO_203}x setZero() at 203 DOF: "
                  f"{y203 / z203:.2f}x ({fmt(y203)} vs {fmt(z203)}): "
                  f"{ok(y203 / z203 <= Y_OVER_ZERO_203)}\n")
        yi = get(Y_INTO, 203)
        if yi:
            out.write(f"  - for reference, into a caller's matrix: {yi / z203:.2f}x ({fmt(yi)}); "
                      "every entry written, so the whole setZero() traffic plus the products "
                      "(no target)\n")
    sl = [(d, get(SL, d) / get(Y, d)) for d in dofs if get(SL, d) and get(Y, d)]
    if sl:
        worst = max(sl, key=lambda x: x[1])
        out.write(f"- Slotine-Li within {SL_OVER_Y}x of standard at every size: worst "
                  f"{worst[1]:.2f}x at {worst[0]} DOF: {ok(worst[1] <= SL_OVER_Y)}\n")
    for key in PRODUCTS:
        pr = [(d, get(key, d) / get(ID, d)) for d in dofs if get(key, d) and get(ID, d)]
        if pr:
            worst = max(pr, key=lambda x: x[1])
            out.write(f"- {key[1]} within {PRODUCT_OVER_ID}x of one inverse dynamics call at "
                      f"every size: worst {worst[1]:.2f}x at {worst[0]} DOF: "
                      f"{ok(worst[1] <= PRODUCT_OVER_ID)}\n")
    out.write("\n")

    if measured_pin:
        out.write("Pinocchio's computeJointTorqueRegressor against ours (same run; both nv x 10 nb, "
                  "the same columns):\n\n")
        out.write("| DOF | Pinocchio | ours (into ws.Y()) | Pinocchio / ours | ours, into a caller's "
                  "matrix | Pinocchio / ours (into) |\n|---:|---:|---:|---:|---:|---:|\n")
        for d in dofs:
            p, y, yi = get(PIN_Y, d), get(Y, d), get(Y_INTO, d)
            if p is None:
                continue
            out.write(f"| {d} | {fmt(p)} | {fmt(y)} | {f'{p / y:.2f}' if y else '-'} | "
                      f"{fmt(yi)} | {f'{p / yi:.2f}' if yi else '-'} |\n")
        p203, y203 = get(PIN_Y, 203), get(Y, 203)
        if p203 and y203:
            sp = p203 / y203
            out.write(f"\nThe paper claims {PAPER_SPEEDUP_AT_200:.0f}x over Pinocchio at 200 DOF: "
                      f"Pinocchio / ours at 203 DOF = {sp:.1f}x, measured in this run: "
                      f"{ok(sp >= PAPER_SPEEDUP_AT_200)}.\n")
        out.write("\n")
    out.write("Context figures (measured elsewhere, AMD EPYC VM class, NOT by this "
              "benchmark) against ours:\n\n")
    out.write("| figure | DOF | context | ours | context / ours |\n|---|---:|---:|---:|---:|\n")
    context_rows = [("setZero() nv x 10 nb", ZERO_CONTEXT, ZERO),
                    ("KDL ChainIdSolver_RNE", KDL_ID_CONTEXT, KDL)]
    if not measured_pin:
        context_rows.insert(0, ("Pinocchio 3.7 computeJointTorqueRegressor", PIN_REGRESSOR, Y))
    for label, table, key in context_rows:
        for d, ns in table.items():
            ours = get(key, d)
            out.write(f"| {label} | {d} | {fmt(ns)} | {fmt(ours)} | "
                      f"{f'{ns / ours:.2f}' if ours else '-'} |\n")
    if y203 and not measured_pin:
        sp = PIN_REGRESSOR[203] / y203
        out.write(f"\nThe paper claims {PAPER_SPEEDUP_AT_200:.0f}x over Pinocchio at 200 DOF: "
                  f"Pinocchio (**context**) / ours at 203 DOF = {sp:.1f}x: "
                  f"{ok(sp >= PAPER_SPEEDUP_AT_200)} (needs <= "
                  f"{fmt(PIN_REGRESSOR[203] / PAPER_SPEEDUP_AT_200)}; depends on the context "
                  f"figure: this run has no Pinocchio rows).\n")
    if ctx:
        out.write("\nRun context: " + ", ".join(
            f"{k}={ctx[k]}" for k in ("date", "host_name", "num_cpus", "mhz_per_cpu",
                                       "library_build_type", "chain_junction",
                                       "states_per_chain", "pinocchio") if k in ctx) + "\n")


if __name__ == "__main__":
    main()
