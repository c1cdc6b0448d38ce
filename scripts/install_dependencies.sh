#!/usr/bin/env bash
# Installs the Debian 12 packages ARDL needs to build, test and benchmark (Clang: the
# sanitizer and fuzzing builds of scripts/run_sanitizer_tests.sh).
set -euo pipefail
packages=(
  build-essential cmake pkg-config python3
  libeigen3-dev liburdfdom-dev libtinyxml2-dev
  libmujoco-dev liborocos-kdl-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libcsv-dev nlohmann-json3-dev
  python3-matplotlib python3-numpy python3-pytest python3-dev pybind11-dev
  clang libclang-rt-14-dev time doxygen
)
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update
$sudo apt-get install -y --no-install-recommends "${packages[@]}"
