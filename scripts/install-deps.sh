#!/usr/bin/env bash
# Installs the Debian 12 packages MADEM needs (run as root, or it uses sudo); with arguments,
# those packages instead (scripts/check-clang.sh: clang libomp-dev).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
PACKAGES=(
  build-essential cmake pkg-config git
  libhdf5-dev hdf5-tools            # serial HDF5 for shared/ and dem/
  libyaml-cpp-dev libeigen3-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev
  libdeal.ii-dev                     # FE stage (brings PETSc, MPI, libhdf5-openmpi)
  openmpi-bin                        # mpirun for fe_contact on several ranks
  libopenblas0-serial                # optimised BLAS under MUMPS (fe_contact: -15 % time per radius against
                                     # the reference BLAS; serial: no threads competing with the MPI ranks)
  python3 python3-numpy python3-h5py python3-matplotlib python3-yaml
  snakemake                          # campaigns (pipelines/)
)
if [ $# -gt 0 ]; then PACKAGES=("$@"); fi
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
