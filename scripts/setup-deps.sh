#!/usr/bin/env bash
# Installs biped9's build and test dependencies from Debian 12 packages.
# Idempotent; run as root (or with sudo) on a fresh machine.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libboost-dev libboost-program-options-dev nlohmann-json3-dev
  libgtest-dev googletest libbenchmark-dev
  # The exported robot files read by their own tools in the tests: MuJoCo (the MJCF), urdfdom's
  # check_urdf (the URDF).
  libmujoco-dev liburdfdom-tools
  # Robots in MJCF (read with tinyxml2) and URDF (urdfdom).
  libtinyxml2-dev liburdfdom-dev
  libbox2d-dev libpng-dev zlib1g-dev libwebp-dev libfreetype-dev fonts-dejavu-core
  # The report's gzipped CSV files (smaller than zlib's at the same CPU).
  libdeflate-dev
  # The OpenGL backends (README, Rendering): OSMesa; EGL surfaceless with Mesa's vendor library
  # and llvmpipe (swrast_dri.so), which --no-install-recommends would leave out.
  libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri
  # The Python module (src/python), for Debian's python3.
  python3-dev python3-numpy pybind11-dev
)
if [[ "${1:-}" == "--test" ]]; then
  # parallel and the Slurm daemons: the sweep's scheduler tests (tests/schedulers).
  # file: CPack's DEB generator (tests/package); python3-pytest: the Python module's tests
  # (tests/python).
  packages+=(file python3-pytest chromium clang libclang-rt-14-dev clang-format libxml2-utils parallel
    slurmctld slurmd slurm-client munge)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  [[ $(id -u) -eq 0 ]] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
