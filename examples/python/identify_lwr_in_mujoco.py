"""Identification of the KUKA LWR IV from a simulated run, from Python: MuJoCo (joint damping and
friction loss on, seeded torque-sensor noise) tracks an exciting Fourier trajectory under computed
torque control; the run's q, qd and measured torque (no accelerations) give the base parameters
with viscous and Coulomb friction by weighted least squares on the filtered regressor, then
physically consistent full parameters. Prints the errors against the model's own parameters and
plots the torque fit; the run is also written as a CSV that `ardl identify` reads:

    PYTHONPATH=build/python /usr/bin/python3 examples/python/identify_lwr_in_mujoco.py \
        [--seconds 30] [--output identify_example]
    build/apps/ardl/ardl identify identify_example/run.csv --friction
"""
import argparse
import pathlib

import numpy as np

import ardl
import ardl.plot

models = pathlib.Path(__file__).resolve().parents[2] / "models"
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--seconds", type=float, default=30.0, help="length of the run [s]")
parser.add_argument("--output", default="identify_example", help="folder for run.csv and fit.png")
args = parser.parse_args()
out = pathlib.Path(args.output)
out.mkdir(parents=True, exist_ok=True)

model = ardl.load_urdf(str(models / "kuka_lwr4.urdf"))
layout = ardl.ParameterLayout.with_joint_parameters(model, viscous=True, coulomb=True, coulomb_width=0.02)
base = ardl.compute_base_parameters(model, layout)
theta = layout.parameters(model)  # the URDF's inertias, damping and friction: MuJoCo's too

options = ardl.SimulationOptions()
options.tau_noise_std, options.seed = 0.02, 3  # N m
sim = ardl.Simulation(model, str(models / "kuka_lwr4.xml"), options)
dt = sim.period
reference = ardl.FourierTrajectory(model)
samples = [reference.evaluate(t) for t in np.linspace(0.0, 10.0, 200, endpoint=False)]
q_s = np.asfortranarray(np.column_stack([s[0] for s in samples]))
gains = ardl.TrackingGains.uniform(model.nv, 10.0, 1.0)
gains.kd = ardl.inertia_scaled_feedback_gains(model, q_s, 20.0, dt)
controller = ardl.ComputedTorqueController(model, layout, base, base.project(theta), gains)

# Row k: the state at t_k and the torque measured over (t_{k-1}, t_k], as the filtered path reads it.
steps = int(round(args.seconds / dt))
t = np.arange(steps) * dt
Q, QD, TAU = (np.zeros((model.nv, steps), order="F") for _ in range(3))
q_d, qd_d, _ = reference.evaluate(0.0)
sim.reset(q_d, qd_d)
tau = np.zeros(model.nv)
for k in range(steps):
    Q[:, k], QD[:, k], TAU[:, k] = sim.q, sim.qd, (sim.tau if k > 0 else tau)
    tau = controller.compute(t[k], sim.q, sim.qd, *reference.evaluate(t[k]))
    sim.step(tau)
header = ",".join(["t"] + [f"{g}_{j}" for g in ("q", "qd", "tau") for j in range(model.nv)])
np.savetxt(out / "run.csv", np.column_stack([t, Q.T, QD.T, TAU.T]), delimiter=",", header=header,
           comments="", fmt="%.17g")

cutoff = 5.0  # Hz; skip the filter's start (a^k < 1e-3 with a = exp(-2 pi cutoff dt))
skip = int(np.ceil(np.log(1e3) / (2 * np.pi * cutoff * dt)))
problem = ardl.stack_filtered_regressors(model, layout, Q, QD, TAU, cutoff, dt, skip, base)
fit = ardl.weighted_least_squares(problem)
truth = base.project(theta)
inertial = [k for k, name in enumerate(base.names) if ".F" not in name]
error = np.linalg.norm((fit.estimate - truth)[inertial]) / np.linalg.norm(truth[inertial])
print(f"{model.name}: {steps} samples of {dt * 1e3:g} ms, {base.size} base parameters, "
      f"condition number {fit.condition_number:.4g}")
print(f"torque residual rms {fit.residual_rms:.3g} N m; inertial base parameters: relative error {error:.3g}")
joints = model.joint_names()
print(f"{'joint':12s} {'Fv identified':>14s} {'(file)':>8s} {'Fc identified':>14s} {'(file)':>8s}")
for j in range(model.nv):
    fv = base.names.index(f"{joints[j]}.Fv")
    fc = base.names.index(f"{joints[j]}.Fc")
    print(f"{joints[j]:12s} {fit.estimate[fv]:14.4f} {truth[fv]:8.4f} {fit.estimate[fc]:14.4f} "
          f"{truth[fc]:8.4f}")

full = ardl.stack_filtered_regressors(model, layout, Q, QD, TAU, cutoff, dt, skip)
physical_options = ardl.PhysicalIdentificationOptions()
physical_options.initial = physical_options.prior = theta
physical = ardl.identify_physically_consistent(model, layout, full, physical_options)
print(f"physically consistent: residual rms {physical.residual_rms:.3g} N m, smallest pseudo-inertia "
      f"eigenvalue {physical.min_pseudo_inertia_eigenvalue.min():.3g}")

n = model.nv
measured = problem.T.reshape(-1, n)
fits = {"base-parameter fit": (problem.W @ fit.estimate).reshape(-1, n),
        "physically consistent": (full.W @ physical.theta).reshape(-1, n)}
ardl.plot.torque_fit_figure(t[skip:], measured, fits, joints, out / "fit.png",
                            "LWR IV in MuJoCo: measured and fitted low-pass filtered torque")
print(f"run: {out / 'run.csv'}, plot: {out / 'fit.png'}")
