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
PACKAGES="blender libtorch-dev pybind11-dev libeigen3-dev cmake g++ make python3-dev python3-numpy python3-pytest libopenblas0-pthread"
skip() { echo "test-blender4: SKIPPED: $*" >&2; exit 0; }
say() { echo "test-blender4: $*" >&2; }

[ "$(id -u)" = 0 ] || skip "needs root (debootstrap, chroot, mount)"
if [ ! -x "$R/usr/bin/blender" ] || [ ! -f "$R/.sinc-packages-ok" ]; then
  free_kb=$(df -Pk "$(dirname "$CACHE")" 2>/dev/null | awk 'NR == 2 {print $4}')
  [ "${free_kb:-0}" -gt $((6 * 1024 * 1024)) ] || skip "less than 6 GB free under $(dirname "$CACHE") for the Debian 13 root"
  command -v debootstrap >/dev/null || apt-get install -y -q debootstrap >/dev/null 2>&1 || skip "debootstrap is not installed and apt-get could not install it"
  mkdir -p "$CACHE"
  if [ ! -x "$R/usr/bin/apt-get" ]; then
    say "creating the Debian 13 root in $R (debootstrap, ~2 min)"
    rm -rf "$R"
    debootstrap --variant=minbase trixie "$R" "$MIRROR" > "$CACHE/debootstrap.log" 2>&1 ||
      { rm -rf "$R"; skip "debootstrap trixie from $MIRROR failed (network?): see $CACHE/debootstrap.log"; }
  fi
  cp /etc/resolv.conf "$R/etc/resolv.conf" 2>/dev/null || true
  say "installing Blender 4.3, LibTorch, pybind11 in the root (~3 min)"
  chroot "$R" /bin/bash -c "apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $PACKAGES" \
    > "$CACHE/apt.log" 2>&1 || skip "apt-get install in the Debian 13 root failed (network?): see $CACHE/apt.log"
  touch "$R/.sinc-packages-ok"
fi

# The source tree (read-write: the build writes python/sinc/_native.cpython-313-*.so, which
# Python 3.11 ignores) and the data cache, mounted into the root for this run only.
mkdir -p "$R/src" "$R/proc" "$CACHE/build"
mounted=()
cleanup() { for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -l "${mounted[$i]}" 2>/dev/null || true; done; }
trap cleanup EXIT
bind() {  # bind SOURCE TARGET (or proc): a machine that may not mount is a skip, said so
  mountpoint -q "$2" && return 0
  if [ "$1" = proc ]; then mount -t proc proc "$2"; else mount --bind "$1" "$2"; fi ||
    skip "cannot mount $2 (no mount privilege here)"
  mounted+=("$2")
}
mkdir -p "$R/sinc-build"
bind proc "$R/proc"
bind "$HERE" "$R/src"
bind "$CACHE/build" "$R/sinc-build"
in_root() { chroot "$R" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/tmp/sinc-home LANG=C.UTF-8 /bin/bash -c "$*"; }

say "Blender $(in_root 'blender -b --version 2>/dev/null | head -1'), $(in_root 'python3 --version')"
say "building the native module inside the root"
in_root "cmake -S /src -B /sinc-build -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DSINC_BUILD_TESTS=OFF -DSINC_BUILD_TOOLS=OFF > /sinc-build/configure.log 2>&1 && \
  cmake --build /sinc-build -j $(nproc) --target _native > /sinc-build/build.log 2>&1" ||
  { tail -n 30 "$CACHE/build/build.log" "$CACHE/build/configure.log" >&2; echo "test-blender4: FAILED: build" >&2; exit 1; }
module=$(cd "$HERE/python/sinc" && ls _native.cpython-313-*.so)
say "built python/sinc/$module"

say "tier 1: tests/blender on Blender 4.3"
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
