#!/usr/bin/env bash
# Installs every build and run dependency of eyeplant from Debian packages.
# Idempotent: packages already present are left as they are.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libnlopt-dev libnlopt-cxx-dev libsundials-dev
  cyclonedds-dev cyclonedds-tools
  libcli11-dev nlohmann-json3-dev libspdlog-dev libfmt-dev libmatio-dev libgsl-dev libsystemd-dev
  libboost-dev libjs-three
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-pil octave fonts-freefont-otf ghostscript
  chromium
  openssl libddsc0debian iproute2
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
echo "install-deps: installing ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
