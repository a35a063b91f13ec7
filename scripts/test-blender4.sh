#!/usr/bin/env bash
# The Blender 4.x test tier (issue "Blender where users are"): a Debian 13 (trixie) root with
# Blender 4.3, Python 3.13 and LibTorch 2.6, cached under build/blender4/root; the project's
# native module is built inside it (build/blender4/build), then
#   1. the in-Blender tests (tests/blender) run on Blender 4.3 from the source tree;
#   2. the add-on is packed with `blender --command extension build` from blender_manifest.toml,
#      installed with `extension install-file` (what "Install from Disk" does), enabled as
#      bl_ext.user_default.sinc_blender, and addon/batch.py generates a motion with it.
# Needs root (debootstrap, chroot, mount) and Debian's mirror the first time. Without them it
# prints "test-blender4: SKIPPED: <why>" and exits 0 (a skip that says so, never a silent pass);
# any failure after the root exists is a failure (exit 1).
#   scripts/test-blender4.sh [pytest args for tier 1]
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
CACHE="${SINC_BLENDER4_CACHE:-$HERE/build/blender4}"
R="$CACHE/root"
MIRROR="${SINC_DEBIAN_MIRROR:-http://deb.debian.org/debian}"
PACKAGES="blender libtorch-dev libgloo-dev pybind11-dev libeigen3-dev nlohmann-json3-dev libtinygltf-dev cmake g++ make python3-dev python3-numpy python3-pytest libopenblas0-pthread"
skip() { echo "test-blender4: SKIPPED: $*" >&2; exit 0; }
say() { echo "test-blender4: $*" >&2; }

[ "$(id -u)" = 0 ] || skip "needs root (debootstrap, chroot, mount)"
. "$HERE/scripts/debian-root.sh"
debian_root trixie 6 "$PACKAGES"

# The source tree (read-write: the build writes python/sinc/_native.cpython-313-*.so, which
# Python 3.11 ignores) and the data cache, mounted into the root for this run only.
mkdir -p "$CACHE/build"
root_bind proc "$R/proc"
root_bind "$HERE" "$R/src"
root_bind "$CACHE/build" "$R/sinc-build"

say "Blender $(in_root 'blender -b --version 2>/dev/null | head -1'), $(in_root 'python3 --version')"
say "building the native module inside the root"
in_root "cmake -S /src -B /sinc-build -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DSINC_BUILD_TESTS=OFF -DSINC_BUILD_TOOLS=OFF > /sinc-build/configure.log 2>&1 && \
  cmake --build /sinc-build -j $(nproc) --target _native > /sinc-build/build.log 2>&1" ||
  { tail -n 30 "$CACHE/build/build.log" "$CACHE/build/configure.log" >&2; echo "test-blender4: FAILED: build" >&2; exit 1; }
module=$(cd "$HERE/python/sinc" && ls _native.cpython-313-*.so)
say "built python/sinc/$module"

say "tier 1: tests/blender on Blender 4.3"
in_root "rm -rf /tmp/sinc-home /tmp/sinc-ext"  # a previous run's installed extension would shadow the source tree
in_root "cd /src && SINC_DATA_CACHE=/src/build/data-cache bash scripts/run-blender-tests.sh $*" ||
  { echo "test-blender4: FAILED: in-Blender tests on 4.3" >&2; exit 1; }

say "tier 2: extension build / install-file / enable / generate"
in_root "set -e; rm -rf /tmp/sinc-home /tmp/sinc-ext; mkdir -p /tmp/sinc-ext/out
  cd /src && SINC_NATIVE_MODULE=/src/python/sinc/$module bash scripts/build-addon.sh /tmp/sinc-ext/legacy.zip >&2
  cd /tmp/sinc-ext && python3 -m zipfile -e legacy.zip . && cd sinc_blender
  blender --command extension build --output-dir /tmp/sinc-ext/out >&2
  zip=\$(ls /tmp/sinc-ext/out/*.zip); echo \"extension: \$zip (\$(du -h \$zip | cut -f1))\" >&2
  blender --command extension install-file -r user_default -e \$zip >&2
  cd /tmp && blender -b --python-exit-code 1 --python /src/addon/batch.py -- --action 'walk forward' \
    --action 'wave with the right hand' --seconds 3 --out /tmp/sinc-ext/out/ext.blend --npz /tmp/sinc-ext/out/ext.npz > /tmp/sinc-ext/batch.log 2>&1 ||
    { cat /tmp/sinc-ext/batch.log >&2; exit 1; }
  grep 'sinc batch: add-on bl_ext.user_default.sinc_blender' /tmp/sinc-ext/batch.log >&2 ||
    { echo 'batch did not use the installed extension:' >&2; cat /tmp/sinc-ext/batch.log >&2; exit 1; }
  test -s /tmp/sinc-ext/out/ext.blend && test -s /tmp/sinc-ext/out/ext.npz" ||
  { echo "test-blender4: FAILED: extension install and generate on 4.3" >&2; exit 1; }
say "passed (Blender 4.3 tiers 1 and 2)"
