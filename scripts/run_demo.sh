#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine and runs the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_dependencies.sh
./scripts/build.sh
./build/apps/ardl-info models/kuka_lwr4.urdf
