#!/usr/bin/env bash
# Installs every Debian 12 package ropewrap needs to build, test, benchmark and run
# (`--fuzz` adds clang and its libFuzzer runtime for `make fuzz`).
# Idempotent: packages already present are left alone, and apt is not called at all when
# nothing is missing. Run as root (or through sudo).
set -euo pipefail

packages=(
  # toolchain
  g++ cmake make pkg-config ccache
  # core
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev
  # images (contrib brings aruco and ximgproc)
  libopencv-dev
  # perception / planning (later stages)
  libnanoflann-dev liborocos-kdl-dev liburdfdom-dev libnlopt-cxx-dev libfcl-dev
  # simulation: MuJoCo, qhull for MuJoCo's CMake config, headless GL (EGL + OSMesa)
  libmujoco-dev libqhull-dev libegl-dev libgl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri
  libosmesa6-dev
  # tests and benchmarks (clang-format: the layout check)
  libgtest-dev libgmock-dev libbenchmark-dev clang-format
)
if [ "${1:-}" = "--fuzz" ]; then packages+=(clang libclang-rt-dev); fi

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

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
