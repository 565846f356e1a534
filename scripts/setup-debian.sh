#!/usr/bin/env bash
# Install every build, test and plot dependency of bladerow on Debian 12 (bookworm).
# Idempotent: apt-get skips what is already installed. Runs apt through sudo only when not root
# (sudo drops the environment, hence `env DEBIAN_FRONTEND=...` on each apt-get).
#   sudo bash scripts/setup-debian.sh      (or, as root: bash scripts/setup-debian.sh)
set -euo pipefail

packages=(
  # build
  cmake g++ make pkg-config
  # library dependencies (Eigen public; SuiteSparse, FFTW, ARPACK, OpenBLAS private). The serial
  # OpenBLAS (bladerow runs its own threads) also becomes, by update-alternatives, the
  # libblas.so.3 / liblapack.so.3 that ARPACK loads.
  libeigen3-dev libsuitesparse-dev libfftw3-dev libarpack2-dev libopenblas-serial-dev
  libtomlplusplus-dev
  # MPI (optional, BLADEROW_WITH_MPI: Monte Carlo studies over ranks, statistics/study_mpi.hpp)
  libopenmpi-dev openmpi-bin
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # plots and reference-data generators
  python3-numpy python3-matplotlib python3-scipy
  # Python bindings (python/, tests/python: Debian's /usr/bin/python3, pybind11, pytest)
  python3-dev pybind11-dev python3-pytest
  # formatting (.clang-format at the repository root)
  clang-format
  # fuzzing (fuzz/: libFuzzer and the sanitizer runtimes come with clang's compiler-rt)
  clang libclang-rt-dev
)

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "setup-debian.sh: must run as root, or sudo must be installed" >&2
  exit 1
fi

"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y --no-install-recommends "${packages[@]}"
echo "setup-debian.sh: all bladerow dependencies are installed"
