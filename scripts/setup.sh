#!/usr/bin/env bash
# Installs what psmbench needs from Debian 12 packages, only what is missing.
# As root it runs apt-get; otherwise it prints the one apt-get line to run.
#   scripts/setup.sh            build, test and report dependencies (deal.II 9.4 included: the
#                               FEM reference in reference_fem/ is part of the build and tests;
#                               openmpi-bin: mpirun, for psm_fem on several ranks and its tests;
#                               lammps: /usr/bin/lmp, the outside solver of adapters/lammps and
#                               its checks, label lammps, skipped without it)
set -euo pipefail
packages=(build-essential cmake ccache libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev
          libyaml-cpp-dev libmuparser-dev libmetis-dev libsuitesparse-dev libgtest-dev libbenchmark-dev
          gnuplot-nox libdeal.ii-dev openmpi-bin lammps clang-format)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup: all dependencies present"
  exit 0
fi
echo "setup: missing: ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "setup: run as root:  apt-get update && apt-get install -y ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
