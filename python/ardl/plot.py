#!/usr/bin/env python3
"""Plots of ARDL's experiments and identifications (headless, Debian's python3-matplotlib).

As a module (`import ardl.plot`) for the examples, and as a script, without the compiled module,
for the `ardl` program:

    plot.py experiment OUTPUT_FOLDER           the plots of an `ardl demo` output folder
    plot.py torque-fit FIT_CSV OUT_PNG [--filtered]
                                               measured and fitted torque per joint (`ardl identify`)

experiment_figures(folder): for each run listed in summary.json: <run>_joint1.png (like the ARDL paper's figures 2-3: joint 1
position and velocity errors, feed-forward and feedback torque, the non-learning windows
shaded), <run>_main_joint.png (the same for the joint with the largest feedback torque in the
feedback-only window, where learning shows most: the shoulder of the LWR IV) and
<run>_all_joints.png (position error and feedback torque of every joint); and
comparison.png (RMS position error and RMS feedback torque per controller and phase).

torque_fit_figure(t, measured, fits, joints, out): one panel per joint, the measured torque and
each fit (a dict label -> array, samples x joints), with the fit's RMS residual in the legend.
"""
import csv
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_log(path):
    """A CSV file with a header row as a dict column name -> numpy array (text for "phase")."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    columns = {}
    for k, name in enumerate(header):
        if name == "phase":
            columns[name] = [r[k] for r in body]
        else:
            columns[name] = np.array([float(r[k]) for r in body])
    return columns


def shade_windows(ax, run):
    for phase in run["phases"]:
        if phase["name"] != "learning":
            ax.axvspan(phase["start"], phase["end"], color="0.85", zorder=0)


def tracking_figure(t, errors, torques, title, out, shaded=()):
    """Two panels like the ARDL paper's figures 2-3: (a) the curves of `errors` ({label: array}),
    (b) those of `torques`; the (start, end) windows in `shaded` in grey (the non-learning ones)."""
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 3.8))
    for ax, curves in ((a, errors), (b, torques)):
        for label, values in curves.items():
            ax.plot(t, values, label=label, lw=0.8)
        for start, end in shaded:
            ax.axvspan(start, end, color="0.85", zorder=0)
        ax.set_xlabel("t [s]")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    a.set_title("(a) errors")
    b.set_title("(b) torques")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def joint_figure(run, log, joints, k, out):
    j = joints[k]
    windows = [(p["start"], p["end"]) for p in run["phases"] if p["name"] != "learning"]
    tracking_figure(log["t"],
                    {f"position error of {j} [rad]": log[f"e_{k}"], f"velocity error of {j} [rad/s]": log[f"ed_{k}"]},
                    {f"feed-forward of {j} [N m]": log[f"tau_ff_{k}"], f"feedback of {j} [N m]": log[f"tau_fb_{k}"]},
                    f"{run['controller']}: learning between the shaded windows", out, windows)


def all_joints_figure(run, log, joints, out):
    t = log["t"]
    fig, axes = plt.subplots(len(joints), 2, figsize=(12, 1.7 * len(joints) + 0.8), sharex=True)
    axes = np.atleast_2d(axes)
    for k, name in enumerate(joints):
        axes[k, 0].plot(t, log[f"e_{k}"], lw=0.7)
        axes[k, 0].set_ylabel(f"{name}\nerror [rad]", fontsize=8)
        axes[k, 1].plot(t, log[f"tau_ff_{k}"], lw=0.7, label="feed-forward")
        axes[k, 1].plot(t, log[f"tau_fb_{k}"], lw=0.7, label="feedback")
        axes[k, 1].set_ylabel("torque [N m]", fontsize=8)
        for ax in axes[k]:
            shade_windows(ax, run)
            ax.grid(alpha=0.3)
    axes[0, 1].legend(loc="upper right", fontsize=8)
    axes[-1, 0].set_xlabel("t [s]")
    axes[-1, 1].set_xlabel("t [s]")
    fig.suptitle(f"{run['controller']}: every joint")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def comparison_figure(runs, out):
    phases = ["feedback", "learning", "frozen"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 3.8))
    width = 0.8 / max(1, len(runs))
    for i, run in enumerate(runs):
        by_name = {p["name"]: p for p in run["phases"]}
        x = np.arange(len(phases)) + i * width
        a.bar(x, [(by_name.get(p, {}).get("all", {}).get("rms_position_error") or 0) for p in phases], width,
              label=run["controller"])
        b.bar(x, [(by_name.get(p, {}).get("all", {}).get("rms_feedback") or 0) for p in phases], width,
              label=run["controller"])
    for ax, title in ((a, "RMS position error [rad]"), (b, "RMS feedback torque [N m]")):
        ax.set_xticks(np.arange(len(phases)) + 0.4 - width / 2, phases)
        ax.set_title(title)
        ax.set_yscale("log")
        ax.grid(alpha=0.3, axis="y")
    a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def torque_fit_figure(t, measured, fits, joints, out, title="torque fit"):
    """measured: samples x joints; fits: {label: samples x joints}; writes the PNG `out`."""
    measured = np.asarray(measured)
    n = measured.shape[1]
    fig, axes = plt.subplots(n, 1, figsize=(11, 1.6 * n + 0.9), sharex=True)
    axes = np.atleast_1d(axes)
    for k in range(n):
        ax = axes[k]
        ax.plot(t, measured[:, k], lw=1.4, color="0.2", label="measured")
        for label, fit in fits.items():
            fit = np.asarray(fit)
            rms = float(np.sqrt(np.mean((fit[:, k] - measured[:, k]) ** 2)))
            ax.plot(t, fit[:, k], lw=0.8, label=f"{label} (rms residual {rms:.3g})")
        ax.set_ylabel(f"{joints[k]}\n[N m]", fontsize=8)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=7)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def torque_fit_from_csv(fit_csv, out, filtered=False):
    """The figure of an `ardl identify` fit.csv (columns t, tau_J, fit_J, physical_J)."""
    log = read_log(fit_csv)
    joints = [name[len("tau_"):] for name in log if name.startswith("tau_")]
    measured = np.column_stack([log[f"tau_{j}"] for j in joints])
    fits = {"base-parameter fit": np.column_stack([log[f"fit_{j}"] for j in joints])}
    if all(f"physical_{j}" in log for j in joints):
        fits["physically consistent"] = np.column_stack([log[f"physical_{j}"] for j in joints])
    what = "low-pass filtered torque" if filtered else "torque"
    torque_fit_figure(log["t"], measured, fits, joints, out, f"identification: measured and fitted {what}")


def experiment_figures(folder):
    """Every plot of an `ardl demo` output folder (see the module's docstring)."""
    folder = pathlib.Path(folder)
    runs = json.loads((folder / "summary.json").read_text())["runs"]
    for run in runs:
        if not run.get("csv"):
            continue
        log = read_log(run["csv"])
        if len(log["t"]) == 0:
            continue
        joints = run["joints"]
        joint_figure(run, log, joints, 0, folder / f"{run['name']}_joint1.png")
        first = run["phases"][0]["rms_feedback"]
        main_joint = max(range(len(joints)), key=lambda k: first[k] or 0)
        joint_figure(run, log, joints, main_joint, folder / f"{run['name']}_main_joint.png")
        all_joints_figure(run, log, joints, folder / f"{run['name']}_all_joints.png")
    comparison_figure(runs, folder / "comparison.png")


def main(argv):
    usage = "usage: plot.py experiment OUTPUT_FOLDER | plot.py torque-fit FIT_CSV OUT_PNG [--filtered]"
    if len(argv) == 2 and argv[0] == "experiment":
        experiment_figures(argv[1])
    elif len(argv) in (3, 4) and argv[0] == "torque-fit" and argv[3:] in ([], ["--filtered"]):
        torque_fit_from_csv(argv[1], argv[2], filtered=len(argv) == 4)
    else:
        sys.exit(usage)


if __name__ == "__main__":
    main(sys.argv[1:])
