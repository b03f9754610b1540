#!/usr/bin/env bash
# Installs eyeplant's dependencies from Debian packages: those to build and run it (the main job's), and with
# --tests also those only the test suite uses (GoogleTest and benchmark, pytest and matplotlib, Octave, headless
# Chromium, ghostscript and fonts for the figures' checks, openssl for the DDS Security keys, iproute2 for the
# multi-host namespaces, clang-format for the formatting check). ccache is installed with either, and used by
# deploy/main-job.sh and deploy/test.sh.
# Idempotent: packages already present are left as they are.
# Usage: install-deps.sh [--tests]
set -euo pipefail

build_and_run=(
  build-essential cmake pkg-config ccache
  libeigen3-dev libnlopt-dev libnlopt-cxx-dev libsundials-dev
  cyclonedds-dev cyclonedds-tools libddsc0debian
  libcli11-dev nlohmann-json3-dev libspdlog-dev libfmt-dev libmatio-dev libgsl-dev libsystemd-dev
  libboost-dev libjs-three
  gnuplot-nox
  pybind11-dev python3-dev python3-numpy
)
tests_only=(
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-pytest python3-matplotlib python3-pil octave fonts-freefont-otf ghostscript
  chromium
  openssl iproute2
  clang-format
)

packages=("${build_and_run[@]}")
what="build and run"
case "${1:-}" in
  --tests) packages+=("${tests_only[@]}"); what="build, run and test" ;;
  "") ;;
  *) echo "install-deps: unknown argument '$1' (the only one is --tests, for the test suite's packages too)" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages to $what eyeplant already installed"
  exit 0
fi

sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
echo "install-deps: installing ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
