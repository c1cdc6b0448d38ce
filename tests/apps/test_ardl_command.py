#!/usr/bin/env python3
"""The `ardl` command as a user runs it: bad options give one line and exit 2; a short demo
writes the CSV logs, summary.json (whose figures are recomputed here from the CSV) and the
plots; identify refuses bad input with one line; a diverging run exits 1 and keeps what it logged.

usage: test_ardl_command.py ARDL_EXECUTABLE WORK_FOLDER
"""
import csv
import json
import math
import pathlib
import shutil
import subprocess
import sys

ardl, work = sys.argv[1], pathlib.Path(sys.argv[2])
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
failures = []
passed = 0


def check(condition, what):
    global passed
    if condition:
        passed += 1
    else:
        failures.append(what)
        print("FAILED:", what)


def run(*args):
    return subprocess.run([ardl, *args], capture_output=True, text=True, timeout=600)


# Bad options: one clear line on stderr, exit code 2.
for args, needle in [(["demo", "--bogus"], "--bogus"), (["demo", "--rate", "-5"], "must be positive"),
                     (["demo", "--controllers", "pid"], "pid"), (["frobnicate"], "frobnicate"),
                     (["demo", "--gamma", "abc"], "abc")]:
    r = run(*args)
    lines = r.stderr.strip().splitlines()
    check(r.returncode == 2, f"{args}: exit code {r.returncode}, expected 2")
    check(len(lines) == 1 and needle in r.stderr, f"{args}: stderr {r.stderr!r}")
r = run("demo", "--feedback-end", "5", "--learning-end", "4")
check(r.returncode == 2 and "feedback-end" in r.stderr and len(r.stderr.strip().splitlines()) == 1,
      f"inverted phases: {r.returncode} {r.stderr!r}")

# info: figures with units and significant digits, no -0.00000.
r = run("info")
check(r.returncode == 0 and "kg m^2" in r.stdout and "-0.00000" not in r.stdout
      and "mass welded to the fixed base = 1.210325 kg (not part of the dynamics)" in r.stdout,
      f"ardl info output: {r.stdout!r}")

# check: every diagnostic listed, forward dynamics, parity with the MJCF beside the file.
root = pathlib.Path(__file__).resolve().parents[2]
r = run("check", str(root / "models" / "kuka_lwr4.urdf"))
check(r.returncode == 0 and "diagnostics: none" in r.stdout and "MuJoCo parity with" in r.stdout
      and ": ok" in r.stdout and "result: ok" in r.stdout, f"check lwr4: {r.returncode} {r.stdout!r}")
cad = root / "tests" / "data" / "corpus" / "cad_inertia_errors.urdf"
r = run("check", str(cad))
listed = [line for line in r.stdout.splitlines() if line.startswith("    [")]
count = [line for line in r.stdout.splitlines() if "diagnostics:" in line][0].split()[-1]
check(r.returncode == 0 and len(listed) == int(count) and len(listed) >= 2 and "result: ok" in r.stdout,
      f"check cad file: {r.returncode} {r.stdout!r}")
r = run("check", str(cad), "--strict")
check(r.returncode == 1 and "PROBLEM" in r.stdout and "problem" in r.stdout.splitlines()[-1],
      f"check --strict: {r.returncode} {r.stdout!r}")
r = run("check", str(root / "tests" / "data" / "bad" / "joint_cycle.urdf"))
check(r.returncode == 1 and "load: FAILED" in r.stdout and "cycle" in r.stdout, f"check bad file: {r.stdout!r}")
r = run("check", str(root / "models" / "kuka_lwr4.urdf"), "--mjcf", str(root / "models" / "franka_panda.xml"))
check(r.returncode == 1 and "MuJoCo parity with" in r.stdout and "FAILED" in r.stdout,
      f"check against another robot's MJCF: {r.returncode} {r.stdout!r}")
mimic = root / "tests" / "data" / "bad" / "mimic_joint.urdf"
r = run("check", str(mimic), "--no-mujoco")
check(r.returncode == 1 and "load: FAILED" in r.stdout and "--mimic independent" in r.stdout,
      f"check mimic file: {r.returncode} {r.stdout!r}")
r = run("info", str(root / "models" / "franka_panda.xml"))
check(r.returncode == 0 and "panda_joint7" in r.stdout and "nv = 7" in r.stdout, f"info on an MJCF: {r.stdout!r}")
r = run("info", "--floating-base", str(root / "models" / "kuka_lwr4.urdf"))
check(r.returncode == 0 and "nq = 14, nv = 13" in r.stdout and "root_joint       floating" in r.stdout
      and "C(q, qd) [" in r.stdout, f"info --floating-base: {r.returncode} {r.stdout!r} {r.stderr!r}")
r = run("info", str(mimic), "--mimic", "independent")
check(r.returncode == 0 and "mimic joint" in r.stdout and "finger_joint2" in r.stdout,
      f"info --mimic independent: {r.returncode} {r.stdout!r}")
r = run("info", str(mimic), "--mimic", "coupled")
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, f"info --mimic coupled: {r.stderr!r}")
r = run("check", "/nonexistent.urdf")
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, f"check missing file: {r.stderr!r}")

# A short demo with every controller.
out = work / "demo"
r = run("demo", "--feedback-end", "1", "--learning-end", "3", "--end", "4", "-o", str(out))
check(r.returncode == 0, f"short demo exit code {r.returncode}: {r.stderr}")
summary = json.loads((out / "summary.json").read_text())
runs = {run_["controller"]: run_ for run_ in summary["runs"]}
check(sorted(runs) == ["composite_adaptive", "computed_torque", "direct_adaptive", "feedback",
                      "semi_parametric_gaussian_mixture", "semi_parametric_rbf_network"], f"runs {sorted(runs)}")
for name, run_ in runs.items():
    check(run_["status"] == "completed", f"{name}: {run_['status']}")
    for png in (f"{name}_joint1.png", f"{name}_all_joints.png"):
        check((out / png).stat().st_size > 10000, f"{png} missing or empty")
    with open(run_["csv"], newline="") as f:
        rows = list(csv.DictReader(f))
    n = len(run_["joints"])
    for phase in run_["phases"]:
        mine = [row for row in rows if row["phase"] == phase["name"]]
        check(len(mine) == phase["rows"], f"{name} {phase['name']}: {len(mine)} rows, summary {phase['rows']}")
        for j in range(n):
            e = [float(row[f"e_{j}"]) for row in mine]
            fb = [float(row[f"tau_fb_{j}"]) for row in mine]
            rms = math.sqrt(sum(x * x for x in e) / len(e))
            check(math.isclose(rms, phase["rms_position_error"][j], rel_tol=1e-12, abs_tol=1e-300),
                  f"{name} {phase['name']} joint {j}: RMS error {rms} vs {phase['rms_position_error'][j]}")
            check(math.isclose(max(abs(x) for x in e), phase["max_position_error"][j], rel_tol=1e-15),
                  f"{name} {phase['name']} joint {j}: max error")
            rms_fb = math.sqrt(sum(x * x for x in fb) / len(fb))
            check(math.isclose(rms_fb, phase["rms_feedback"][j], rel_tol=1e-12, abs_tol=1e-300),
                  f"{name} {phase['name']} joint {j}: RMS feedback")
        if name == "feedback" or phase["name"] == "feedback":
            check(all(float(row[f"tau_ff_{j}"]) == 0.0 for row in mine for j in range(n)),
                  f"{name} {phase['name']}: feed-forward not zero")
check("composite_adaptive" in r.stdout and "param. error" in r.stdout, "comparison table printed")

# A floating robot from its MJCF (the free-flying arm of the tests: free, hinge and ball joints):
# the semi-parametric controllers are skipped with a note, the others run on the group errors;
# the CSV has nq columns for q and q_d, nv for the rest, named per velocity coordinate.
space_robot = pathlib.Path(__file__).resolve().parent.parent / "data" / "mjcf" / "space_robot.xml"
out = work / "floating"
r = run("demo", "--model", str(space_robot), "-c", "composite_adaptive,semi_parametric_rbf_network",
        "--amplitude", "0.2", "--feedback-end", "1", "--learning-end", "3", "--end", "4", "-o", str(out))
check(r.returncode == 0, f"floating demo exit code {r.returncode}: {r.stderr}")
check("skipped semi_parametric_rbf_network" in r.stdout and "11 velocity coordinates" in r.stdout,
      f"floating demo output: {r.stdout!r}")
summary = json.loads((out / "summary.json").read_text())["runs"]
check([run_["controller"] for run_ in summary] == ["composite_adaptive"], f"floating runs {summary}")
run_ = summary[0]
check(run_["status"] == "completed", f"floating demo: {run_['status']}")
check(run_["joints"][:2] == ["base_wx", "base_wy"] and run_["joints"][-1] == "wrist_z" and len(run_["joints"]) == 11,
      f"floating demo coordinates {run_['joints']}")
with open(run_["csv"], newline="") as f:
    header = next(csv.reader(f))
check("q_12" in header and "q_d_12" in header and "q_13" not in header and "e_10" in header and "e_11" not in header,
      "floating demo CSV: q with nq = 13 columns, e with nv = 11")
check((out / "composite_adaptive_all_joints.png").stat().st_size > 10000, "floating demo plot")

# identify on bad input: one line naming what is wrong; 2 for options, 1 for the data.
r = run("identify", "/nonexistent.csv")
check(r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1, f"identify missing file: {r.stderr!r}")
bad = work / "missing_column.csv"
bad.write_text("t," + ",".join(f"{g}_{j}" for g in ("q", "qd", "tau") for j in range(7) if (g, j) != ("tau", 3))
               + "\n" + ",".join(["0"] * 21) + "\n")
r = run("identify", str(bad), "-o", str(work / "identify_bad"))
check(r.returncode == 1 and len(r.stderr.strip().splitlines()) == 1 and "no column 'tau_lwr_joint_4'" in r.stderr
      and str(bad) in r.stderr, f"identify missing column: {r.returncode} {r.stderr!r}")
log = json.loads((out / "summary.json").read_text())["runs"][0]["csv"]
r = run("identify", log, "--cutoff", "80", "-o", str(work / "identify_nyquist"))
check(r.returncode == 1 and "Nyquist" in r.stderr and len(r.stderr.strip().splitlines()) == 1,
      f"identify cut-off above Nyquist: {r.returncode} {r.stderr!r}")

# A diverging run (an absurd adaptation gain) ends with exit code 1 and keeps its log.
out = work / "diverging"
r = run("demo", "-c", "direct_adaptive", "--gamma", "1e9", "--feedback-end", "0.5",
        "--learning-end", "3", "--end", "4", "-o", str(out), "--no-plots")
check(r.returncode == 1 and "diverged" in r.stderr, f"diverging run: {r.returncode} {r.stderr!r}")
summary = json.loads((out / "summary.json").read_text())["runs"][0]
check(summary["status"].startswith("diverged"), f"status {summary['status']}")
check(summary["phases"][0]["completed"], "the feedback phase before the divergence is summarised")
with open(summary["csv"], newline="") as f:
    check(len(list(csv.DictReader(f))) >= 50, "the CSV keeps the rows logged before the divergence")

print(f"{passed} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
