#!/usr/bin/env bash
# Installs what Shoal needs and is missing; safe to run again (it only installs what is absent).
#   - Debian packages (compilers' libraries: Eigen, HDF5, TinyXML2, Open MPI, GoogleTest, Benchmark; clang and
#     its sanitizer and libFuzzer runtimes for tests/fuzz)
#   - a Python venv in .venv with CMake >= 3.31.9 (Debian's 3.25 cannot drive nvcc 13), numpy, h5py,
#     matplotlib, and pyvista/vtk for the offscreen check that the XDMF output opens in VTK.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential git python3-venv libeigen3-dev libhdf5-dev hdf5-tools libopenmpi-dev openmpi-bin
          libtinyxml2-dev libgtest-dev libgmock-dev libbenchmark-dev clang libclang-rt-dev
          libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1 libxrender1 libxext6)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo_cmd apt-get -o DPkg::Lock::Timeout=300 update -q
  $sudo_cmd apt-get -o DPkg::Lock::Timeout=300 install -y -q --no-install-recommends "${missing[@]}"
fi

# Python: Debian's python3 with venv (pyenv's python, if first on PATH, works as well).
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3
if [ ! -x .venv/bin/python3 ]; then
  echo "setup: creating .venv"
  "$py" -m venv .venv
fi
need_pip=()
.venv/bin/python3 -c 'import numpy' 2>/dev/null || need_pip+=(numpy)
.venv/bin/python3 -c 'import h5py' 2>/dev/null || need_pip+=(h5py)
.venv/bin/python3 -c 'import matplotlib' 2>/dev/null || need_pip+=(matplotlib)
.venv/bin/python3 -c 'import pyvista' 2>/dev/null || need_pip+=(pyvista vtk)
.venv/bin/python3 -c 'import pytest' 2>/dev/null || need_pip+=(pytest)
if ! .venv/bin/cmake --version 2>/dev/null | awk 'NR==1{split($3,v,"."); exit !((v[1]>3)||(v[1]==3&&v[2]>31)||(v[1]==3&&v[2]==31&&v[3]>=9))}'; then
  need_pip+=("cmake>=3.31.9")
fi
if [ ${#need_pip[@]} -gt 0 ]; then
  echo "setup: pip installing ${need_pip[*]}"
  .venv/bin/pip install -q --disable-pip-version-check "${need_pip[@]}"
fi
echo "setup: ok ($(.venv/bin/cmake --version | head -1))"
