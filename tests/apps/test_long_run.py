#!/usr/bin/env python3
"""The 60 s version of scripts/run_long_runs.sh: the rigid-body controllers of `ardl demo` for 60 s
of simulated time with sensor noise, checked by check_long_run.py. (The semi-parametric ones are
left out: with this noise they drift on the LWR IV's wrist, whose feedback gain is 0.0014 N m s/rad;
docs/semi_parametric.md, "Limits".)

usage: test_long_run.py ARDL_BINARY OUTPUT_FOLDER"""
import os
import subprocess
import sys

ardl, out = sys.argv[1], sys.argv[2]
subprocess.run([ardl, "demo", "-q", "--no-plots", "-c", "feedback,computed_torque,direct_adaptive,composite_adaptive",
                "--end", "60", "--feedback-end", "16",
                "--learning-end", "44", "--log-rate", "10", "--q-noise", "1e-4", "--qd-noise", "1e-3",
                "--tau-noise", "0.05", "--seed", "7", "-o", out], check=True)
checker = os.path.join(os.path.dirname(os.path.abspath(__file__)), "check_long_run.py")
sys.exit(subprocess.run([sys.executable, checker, out]).returncode)
