#!/usr/bin/env bash
# Installs the Debian packages cubemono needs (Debian 12, run as root). Idempotent: only
# missing packages are installed, so a second run does nothing and needs no network.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libgmp-dev libmpfr-dev libeigen3-dev libboost-dev catch2 nlohmann-json3-dev libcli11-dev
  texlive-latex-base texlive-latex-recommended
  pybind11-dev python3-pybind11 python3-dev python3-numpy python3-scipy python3-pytest
  python3-matplotlib
  clang libclang-rt-14-dev
)

# --bench adds the peers' BLAS: SciPy on OpenBLAS (not needed by the tests).
if [ "${1:-}" = "--bench" ]; then
  packages+=(libopenblas0-pthread)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed" >&2
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages (${missing[*]}); run this script as root" >&2
  exit 2
fi

echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
