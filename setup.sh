#!/usr/bin/env bash
# iDEM set-up: installs every Debian package the build, the tests and the cases need, then builds
# iDEM and installs it into /usr/local (liggghts-idem on PATH). Idempotent: packages already
# present are not reinstalled; the build is incremental. Run as root on Debian 12.
#   bash setup.sh            install packages, build, install
#   bash setup.sh --no-build install packages only
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"

PACKAGES=(
  # toolchain
  build-essential cmake git pkg-config
  # unpacking the OpenFOAM source package (prepare-headers.sh: tar -xj)
  bzip2 xz-utils
  # DEM: Debian's LIGGGHTS 3.8 and its MPI
  liggghts libliggghts-dev libopenmpi-dev openmpi-bin
  # core: linear algebra and exact convex hulls
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # post-processing of validation runs (run with /usr/bin/python3)
  python3 python3-numpy python3-matplotlib python3-scipy
  # CFD side of the coupler (openfoam-examples: the tutorials the idemFoam tests compare with)
  openfoam openfoam-examples bc
  # peak-memory figures of the benchmarks (/usr/bin/time -v)
  time
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
[[ "${1:-}" == "--no-build" ]] && exit 0

# OpenFOAM ships no headers: idemFoam compiles against the matching source package
# (pinned to 1912.200626), unpacked once into /usr/local/share/idem/openfoam-src.
bash foam-coupler/openfoam/prepare-headers.sh

BUILD_DIR=${IDEM_BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr/local
cmake --build "$BUILD_DIR" -j"$(nproc)"
cmake --install "$BUILD_DIR" > /dev/null
echo "setup: iDEM built in $BUILD_DIR and installed: $(command -v liggghts-idem)"
