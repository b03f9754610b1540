#!/usr/bin/env bash
# Sets up a fresh machine and runs the whole test suite (unit, validation, integration, Python and Octave, the
# installed package).
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh --tests
. deploy/cmake-configure.sh
eyeplant_configure -DEYEPLANT_BUILD_TESTS=ON
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 900
