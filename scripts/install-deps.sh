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
  # Node.js and npm (three.js reads our glTF in tests/js; scripts/build-word-vectors.sh) are
  # installed from Debian only where no node is on the PATH: machines with Node.js from elsewhere
  # already have it and Debian's package would conflict.
)
command -v node >/dev/null 2>&1 || PKGS+=(nodejs npm)
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# three.js for the glTF test, at the version package-lock.json pins (after the packages below).
npm_packages() {
  if [ ! -d "$ROOT/tests/js/node_modules/three" ]; then
    echo "install-deps: npm ci in tests/js (three.js)"
    npm ci --prefix "$ROOT/tests/js" --no-audit --no-fund --loglevel=error
  fi
}
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  npm_packages
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
npm_packages
