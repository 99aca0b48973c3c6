#!/usr/bin/env bash
# Install boresight's build and run dependencies from Debian 12 packages.
# Idempotent: installs only what is missing; run as root (or with sudo).
# Usage: scripts/install-deps.sh [--test] [--fuzz]
#   --test adds the test-only tools; --fuzz adds clang with libFuzzer and the
#   sanitizer runtimes (the sanitizer stage of scripts/test.sh: scripts/sanitize.sh,
#   scripts/fuzz.sh, docs/reliability.md)
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libsimbody-dev libeigen3-dev liburdfdom-dev libconsole-bridge-dev libtinyxml-dev
  libassimp-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libhdf5-dev hdf5-tools libssl-dev libsqlite3-dev sqlite3 libpng-dev
  libopenmpi-dev openmpi-bin
  libegl-dev libgl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri libgbm1
  ffmpeg gnuplot-nox
  libnlopt-cxx-dev
  libspectra-dev python3-numpy python3-h5py
  pybind11-dev python3-dev
  ffmpeg gnuplot-nox libfreetype-dev fonts-dejavu-core
  libgtest-dev libbenchmark-dev
)
for arg in "$@"; do
  case "$arg" in
    --test)
      packages+=(octave octave-control)
      # Python module tests (pandas: campaign results as a DataFrame; optional for the module itself)
      packages+=(python3-pytest python3-pandas) ;;
    --fuzz)
      # Fuzz targets and the sanitizer build (docs/reliability.md).
      packages+=(clang libclang-rt-14-dev) ;;
    *) echo "install-deps: unknown option '$arg' (--test, --fuzz)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
