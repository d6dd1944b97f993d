#!/usr/bin/env bash
# Installs the Debian 12 packages Sortie builds and runs with. Idempotent; needs root (or sudo).
set -euo pipefail
packages=(
  build-essential cmake ninja-build git pkg-config
  libexpat1-dev libeigen3-dev libnlopt-cxx-dev libsundials-dev libhdf5-dev hdf5-tools
  libgtest-dev libgmock-dev libomp-dev librandom123-dev libmatio-dev
  libopenmpi-dev openmpi-bin libssl-dev
  python3-matplotlib python3-h5py python3-numpy
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
