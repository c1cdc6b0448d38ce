#!/usr/bin/env bash
# Configures and builds ARDL (Release, -O3, tuned for this machine) into ./build.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DARDL_NATIVE=ON "$@"
cmake --build build -j "$(nproc)"
