#!/usr/bin/env bash
# Installs everything SINC for Blender needs on a fresh Debian 12 (idempotent).
# Run as root, or with sudo available.
set -euo pipefail
PKGS=(
  build-essential cmake pkg-config git xz-utils
  libtorch-dev libgloo-dev libopenblas0-pthread libeigen3-dev zlib1g-dev
  nlohmann-json3-dev libcli11-dev libtinygltf-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-setuptools python3-pip python3-venv
  libgtest-dev libgmock-dev libbenchmark-dev
  blender patchelf
  # npm (only for scripts/build-word-vectors.sh; the store is committed) is not installed here:
  # machines with Node.js from elsewhere already have it and Debian's package would conflict.
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
