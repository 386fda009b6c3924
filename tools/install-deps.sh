#!/usr/bin/env bash
# Installs the Debian 12 packages gyrify needs to build, test and plot. Idempotent: packages already
# present are skipped, and nothing is installed when all are there. Debian packages only.
# The Trilinos set is the minimal one that satisfies NOXConfig.cmake and MueLuConfig.cmake (see
# docs/install.md); libptscotch-dev is needed because Zoltan's imported targets link it by path.
set -euo pipefail

build_tools=(g++ make cmake pkg-config git ca-certificates)
trilinos=(trilinos-dev libtrilinos-amesos-dev libtrilinos-amesos2-dev libtrilinos-anasazi-dev
  libtrilinos-aztecoo-dev libtrilinos-belos-dev libtrilinos-epetra-dev libtrilinos-epetraext-dev
  libtrilinos-galeri-dev libtrilinos-ifpack-dev libtrilinos-ifpack2-dev libtrilinos-intrepid2-dev
  libtrilinos-isorropia-dev libtrilinos-kokkos-dev libtrilinos-kokkos-kernels-dev libtrilinos-ml-dev
  libtrilinos-muelu-dev libtrilinos-nox-dev libtrilinos-rtop-dev libtrilinos-sacado-dev
  libtrilinos-shards-dev libtrilinos-shylu-dev libtrilinos-stratimikos-dev libtrilinos-teko-dev
  libtrilinos-teuchos-dev libtrilinos-thyra-dev libtrilinos-tpetra-dev libtrilinos-trilinosss-dev
  libtrilinos-triutils-dev libtrilinos-xpetra-dev libtrilinos-zoltan-dev libtrilinos-zoltan2-dev
  libptscotch-dev)
libs=(libopenmpi-dev openmpi-bin libhdf5-openmpi-dev libmetis-dev libyaml-cpp-dev
  libmumps-dev  # the direct route (solvers/SymmetricFactorization.cpp)
  libopenblas0-serial)  # optimised BLAS for MUMPS' dense fronts (2x faster factorisations than
                        # the reference BLAS; serial: all parallelism is MPI)
tests=(libgtest-dev  # tests/CMakeLists.txt: find_package(GTest REQUIRED)
  slurmctld slurmd slurm-client munge)  # tests/slurm: a single-node SLURM cluster runs a sweep
python=(python3 python3-numpy python3-h5py python3-matplotlib python3-yaml
  python3-venv python3-pip python3-setuptools python3-wheel)  # the tools as a package in a venv (tools/README.md)
viz=(python3-paraview  # ParaView 5.11 (pvpython, pvbatch): tests/integration/test_paraview_reader.py
  xvfb xauth)  # an X server for pvbatch's pictures without a display (tools/render_paraview.py)

wanted=("${build_tools[@]}" "${trilinos[@]}" "${libs[@]}" "${tests[@]}" "${python[@]}" "${viz[@]}")
missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#wanted[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
