#!/usr/bin/env bash
# Sets up a fresh machine and runs the whole test suite (unit, validation, integration, Python and Octave, the
# installed package).
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 900
