#!/usr/bin/env bash
# Installs the Debian 12 packages sloshwing builds and runs with. Idempotent: packages already
# installed are left alone and apt is not touched at all when nothing is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  clang-format                        # the C++ style the Format test checks (.clang-format)
  libeigen3-dev                       # dense linear algebra (structure, p-k solver)
  libboost-dev libboost-filesystem-dev # Boost.DLL plugin loading, filesystem paths
  libhdf5-dev                         # time-history output
  paraview paraview-dev python3-paraview xvfb  # VTK 9 (ParaView's own build) and pvbatch
  libspdlog-dev libfmt-dev            # logging
  libgtest-dev libgmock-dev           # tests
  libbenchmark-dev                    # benchmarks
  libtomlplusplus-dev                 # case files
  libcli11-dev                        # command line
  openmpi-bin libopenmpi-dev          # sweeps over MPI ranks
  python3-h5py python3-matplotlib python3-numpy  # viz/ plotting scripts
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
