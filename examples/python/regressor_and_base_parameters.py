"""Load a robot, compute its regressor and base parameters, and check what they promise.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/regressor_and_base_parameters.py [robot.urdf]
"""
import pathlib
import sys

import numpy as np

import ardl

urdf = sys.argv[1] if len(sys.argv) > 1 else str(pathlib.Path(__file__).resolve().parents[2] / "models" / "kuka_lwr4.urdf")
model = ardl.load_urdf(urdf)
layout = ardl.ParameterLayout.with_joint_parameters(model, viscous=True)
ws = ardl.Workspace(model, layout)
base = ardl.compute_base_parameters(model, layout)
print(f"{model.name}: {model.nv} joints, {layout.size} parameters, {base.size} base parameters")

rng = np.random.default_rng(0)
q, qd, qdd = rng.uniform(-1, 1, (3, model.nv))
Y = ardl.inverse_dynamics_regressor(model, ws, layout, q, qd, qdd)
theta = layout.parameters(model)
tau = Y @ theta
tau_rnea = ardl.inverse_dynamics(model, ws, q, qd, qdd) + theta[model.num_parameters:] * qd
print("tau = Y theta:         ", np.array2string(tau, precision=4))
print("|Y theta - RNEA - Fv qd|:", f"{np.abs(tau - tau_rnea).max():.1e}")
print("|Y_b theta_b - Y theta|: ", f"{np.abs(base.reduce(Y) @ base.project(theta) - tau).max():.1e}")
print("identifiable alone:", ", ".join(layout.names[k] for k in base.identifiable_alone()[:6]), "...")
