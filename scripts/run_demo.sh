#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine and runs the main job: `ardl demo`, the
# adaptive-control experiment on the bundled KUKA LWR IV in MuJoCo (every controller; CSV logs,
# summary.json, plots and a comparison table in ./ardl_demo_output). Options are passed on to
# `ardl demo` (see ./build/apps/ardl/ardl demo --help).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_dependencies.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DARDL_NATIVE=ON
# Only what the demo needs: the library, the simulation library and the command.
cmake --build build -j "$(nproc)" --target ardl_cli
./build/apps/ardl/ardl demo "$@"
