#!/usr/bin/env python3
"""Draws the plots of an `ardl demo` output folder (headless, Debian's python3-matplotlib).

For each run listed in summary.json: <run>_joint1.png (like the ARDL paper's figures 2-3: joint 1
position and velocity errors, feed-forward and feedback torque, the non-learning windows
shaded), <run>_main_joint.png (the same for the joint with the largest feedback torque in the
feedback-only window, where learning shows most: the shoulder of the LWR IV) and
<run>_all_joints.png (position error and feedback torque of every joint); and
comparison.png (RMS position error and RMS feedback torque per controller and phase).

usage: plot_experiment.py OUTPUT_FOLDER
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


def joint_figure(run, log, joints, k, out):
    j = joints[k]
    t = log["t"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 3.8))
    a.plot(t, log[f"e_{k}"], label="position error [rad]", lw=0.8)
    a.plot(t, log[f"ed_{k}"], label="velocity error [rad/s]", lw=0.8)
    a.set_title(f"(a) position and velocity errors of {j}")
    b.plot(t, log[f"tau_ff_{k}"], label="feed-forward [N m]", lw=0.8)
    b.plot(t, log[f"tau_fb_{k}"], label="feedback [N m]", lw=0.8)
    b.set_title(f"(b) feed-forward and feedback torque of {j}")
    for ax in (a, b):
        shade_windows(ax, run)
        ax.set_xlabel("t [s]")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    fig.suptitle(f"{run['controller']}: learning between the shaded windows")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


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


def main():
    folder = pathlib.Path(sys.argv[1])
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


if __name__ == "__main__":
    main()
