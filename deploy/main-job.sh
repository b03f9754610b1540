#!/usr/bin/env bash
# Sets up a fresh machine and runs the main job on the embedded default plant:
# a saccade-like pulse-step command sequence through the physics plant, and where the eye went.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
build/bin/eyeplant simulate --commands examples/pulse-step.csv --out build/pulse-step-trajectory.csv
echo "trajectory: build/pulse-step-trajectory.csv"
