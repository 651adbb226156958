#!/usr/bin/env bash
# Installs the Debian 12 packages dem2d needs, only those missing. Idempotent; needs root (or sudo).
#   install_deps.sh             build, tests, report, campaigns (snakemake), LAMMPS (lmp: make acceptance, make bench-lammps), ccache (make mutants)
#   install_deps.sh --cluster   also slurm-wlm and munge, for make test-cluster
set -euo pipefail
pkgs=(build-essential cmake git libeigen3-dev libgsl-dev libboost-test-dev libtoml11-dev gnuplot-nox fonts-dejavu-core valgrind clang libclang-rt-14-dev snakemake
      python3-numpy python3-jsonschema python3-jinja2 python3-markdown python3-vtk9 chromium lammps ccache zlib1g-dev python3-venv python3-setuptools python3-wheel python3-pip)
[ "${1:-}" = --cluster ] && pkgs+=(slurm-wlm munge)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install_deps: installing ${missing[*]}" >&2
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q >/dev/null
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null
