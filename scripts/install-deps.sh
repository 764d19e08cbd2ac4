#!/usr/bin/env bash
# Installs the Debian 12 packages flail needs. Idempotent: skips what is already there.
# Run as root (or with sudo available). Set FLAIL_WITH_LIGGGHTS=1 to also install the
# LIGGGHTS peer used by bench/ for side-by-side comparisons, FLAIL_WITH_LAMMPS=1 for the
# LAMMPS peer of the bonded benchmark (bench/run_bond_bench.sh).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev libboost-dev libpng-dev libnlopt-cxx-dev libxxhash-dev gnuplot-nox
  libopenmpi-dev openmpi-bin   # optional for the build: `mpirun flail calibrate` (docs/calibration.md)
  clang libclang-rt-14-dev libomp-14-dev  # the sanitizer and fuzz builds (scripts/sanitize.sh, docs/robustness.md)
  clang-format                            # the layout check (scripts/format.sh --check, .ci/run)
)
if [[ "${FLAIL_WITH_LIGGGHTS:-0}" == "1" ]]; then
  packages+=(liggghts time)
fi
if [[ "${FLAIL_WITH_LAMMPS:-0}" == "1" ]]; then
  packages+=(lammps time)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
