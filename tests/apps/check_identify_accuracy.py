"""`ardl identify` on a simulated run (tests/CMakeLists.txt: after ardl_identify_on_simulated_run):
the inertial base parameters in its identification.json within 1 % of the model's own, the viscous
and Coulomb friction of the shoulder and elbow (joints 1-4, the ones the run excites well) within
15 % of MuJoCo's, and the identified URDF physically consistent. The truth comes from the Python
module (base.project of the model's parameters), not from the program.

usage: check_identify_accuracy.py IDENTIFY_OUTPUT_FOLDER MODEL_URDF
"""
import json
import pathlib
import sys

import numpy as np

import ardl

folder, urdf = pathlib.Path(sys.argv[1]), sys.argv[2]
report = json.loads((folder / "identification.json").read_text())
model = ardl.load_urdf(urdf)
layout = ardl.ParameterLayout.with_joint_parameters(model, viscous=True, coulomb=True, coulomb_width=0.02)
base = ardl.compute_base_parameters(model, layout)
truth = dict(zip(base.names, base.project(layout.parameters(model))))
estimate = {p["name"]: p["value"] for p in report["base_parameters"]}
assert set(estimate) == set(truth), "the program's base parameters are not the module's"

inertial = [n for n in truth if ".F" not in n]
t = np.array([truth[n] for n in inertial])
e = np.array([estimate[n] for n in inertial])
error = np.linalg.norm(e - t) / np.linalg.norm(t)
print(f"inertial base parameters: relative error {error:.3g} ({len(inertial)} parameters)")
failures = [] if error < 0.01 else [f"inertial error {error:.3g} >= 1 %"]
for joint in model.joint_names()[:4]:
    for kind in ("Fv", "Fc"):
        name = f"{joint}.{kind}"
        rel = abs(estimate[name] - truth[name]) / truth[name]
        print(f"{name}: {estimate[name]:.4f} (MuJoCo {truth[name]:.4f}, {100 * rel:.1f} %)")
        if rel > 0.15:
            failures.append(f"{name} off by {100 * rel:.1f} %")
identified = ardl.load_urdf(str(folder / "identified.urdf"), strict=True)  # strict: physical or ModelError
pi = identified.parameters
assert all(ardl.is_physically_consistent(pi[10 * i:10 * i + 10]) for i in range(identified.num_bodies))
print("identified.urdf: every body physically consistent")
if failures:
    sys.exit("; ".join(failures))
