"""Composite adaptive control of the KUKA LWR IV in MuJoCo, from Python, with the paper's protocol:
feedback only, then learning, then the learned model frozen; every estimate starts at zero.
Prints the RMS feedback torque and position error per phase and plots joint 1 like the paper's
figures (position error, feed-forward and feedback torque; non-learning windows shaded).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/adaptive_control_in_mujoco.py \
        [--phases 16 96 112] [--plot joint1.png]
"""
import argparse
import pathlib

import numpy as np

import ardl

models = pathlib.Path(__file__).resolve().parents[2] / "models"
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--phases", nargs=3, type=float, default=[16.0, 96.0, 112.0],
                    metavar=("FEEDBACK_END", "LEARNING_END", "END"))
parser.add_argument("--plot", default="", help="PNG to draw joint 1 into (needs python3-matplotlib)")
args = parser.parse_args()
feedback_end, learning_end, end = args.phases

model = ardl.load_urdf(str(models / "kuka_lwr4.urdf"))
layout = ardl.ParameterLayout.inertial(model)
base = ardl.compute_base_parameters(model, layout)
options = ardl.SimulationOptions()
options.joint_damping = options.joint_friction = False  # the rigid-body model can learn all of it
sim = ardl.Simulation(model, str(models / "kuka_lwr4.xml"), options)
dt = sim.period
reference = ardl.FourierTrajectory(model)

# Gains as `ardl demo` designs them: K_D from the inertia along the reference, P0 normalised by
# the regressor's size per parameter.
samples = [reference.evaluate(t) for t in np.linspace(0.0, 10.0, 200, endpoint=False)]
q_s, qd_s, qdd_s = (np.asfortranarray(np.column_stack([s[k] for s in samples])) for k in range(3))
gains = ardl.TrackingGains.uniform(model.nv, 10.0, 1.0)
gains.kd = ardl.inertia_scaled_feedback_gains(model, q_s, 20.0, dt)
composite = ardl.CompositeAdaptiveOptions()
composite.dt = dt
composite.p0_diagonal = ardl.mass_normalized_adaptation_gains(model, layout, base, q_s, qd_s, qdd_s, 1.0)
composite.lambda0, composite.k0 = 0.1, 10.0 * composite.p0_diagonal.max()
controller = ardl.CompositeAdaptiveController(model, layout, base, gains, composite)

q_d, qd_d, _ = reference.evaluate(0.0)
sim.reset(q_d, qd_d)
steps = int(round(end / dt))
log = {key: np.zeros(steps) for key in ("t", "e1", "ff1", "fb1")}
feedback_sq, error_sq = np.zeros(steps), np.zeros(steps)
for k in range(steps):
    t = k * dt
    controller.learning = feedback_end <= t < learning_end
    q_d, qd_d, qdd_d = reference.evaluate(t)
    # Until feedback_end the estimate is still zero: the torque is the feedback alone.
    tau = controller.compute(t, sim.q, sim.qd, q_d, qd_d, qdd_d)
    controller.learn(sim.tau if k > 0 else tau)
    sim.step(tau)
    fb, e = controller.feedback, controller.position_error
    log["t"][k], log["e1"][k], log["ff1"][k], log["fb1"][k] = t, e[0], tau[0] - fb[0], fb[0]
    feedback_sq[k], error_sq[k] = fb @ fb / model.nv, e @ e / model.nv

theta_true = base.project(layout.parameters(model))
print(f"{model.name}: {base.size} base parameters, {steps} steps of {dt * 1e3:g} ms")
print(f"{'phase':10s} {'RMS tau_fb [N m]':>17s} {'RMS e [rad]':>12s}")
for name, lo, hi in (("feedback", 0.0, feedback_end), ("learning", feedback_end, learning_end),
                     ("frozen", learning_end, end)):
    window = (log["t"] >= lo) & (log["t"] < hi)
    print(f"{name:10s} {np.sqrt(feedback_sq[window].mean()):17.4g} {np.sqrt(error_sq[window].mean()):12.4g}")
error = np.linalg.norm(controller.parameters - theta_true) / np.linalg.norm(theta_true)
print(f"base-parameter error (relative): {error:.3g}")

if args.plot:
    import ardl.plot  # the plots of `ardl demo` (Debian's python3-matplotlib)

    ardl.plot.tracking_figure(log["t"], {"joint 1 position error [rad]": log["e1"]},
                              {"feed-forward [N m]": log["ff1"], "feedback [N m]": log["fb1"]},
                              "composite adaptive control: learning between the shaded windows", args.plot,
                              shaded=[(0.0, feedback_end), (learning_end, end)])
    print(f"plot: {args.plot}")
