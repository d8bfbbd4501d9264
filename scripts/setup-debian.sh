#!/usr/bin/env bash
# Install lubdyn's build and run dependencies from Debian 12 packages.
# Idempotent and non-interactive: re-running it is cheap when everything is present.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libsundials-dev            # CVODE + serial N_Vector (6.4)
  libeigen3-dev              # dense/sparse linear algebra, CG
  libsuitesparse-dev         # CHOLMOD, KLU
  libopenblas-dev            # optimised BLAS for CHOLMOD's supernodal factorisation
  libhdf5-dev hdf5-tools     # trajectory output
  nlohmann-json3-dev         # config parsing
  libcli11-dev               # command line
  libgtest-dev googletest    # unit tests
  libbenchmark-dev           # bench/lubdyn_benchmarks (Google Benchmark)
  clang libclang-rt-14-dev   # the sanitizer build and the libFuzzer target (scripts/test.sh)
  python3-numpy python3-matplotlib python3-h5py   # post-processing scripts only
  python3-mdanalysis         # test: trajectories open in MDAnalysis' H5MD reader
  snakemake                  # campaigns (workflow/Snakefile)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
