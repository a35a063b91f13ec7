#!/usr/bin/env bash
# The self-contained add-on on a machine without LibTorch (issue "Blender where users are"):
# builds `scripts/build-addon.sh --self-contained`, then, in a clean Debian 12 root that has
# Blender and numpy (which official Blender builds bundle) and nothing of ours (cached under
# build/clean-bookworm/root; checked: no LibTorch, no OpenBLAS), installs the zip into a fresh
# Blender user folder, enables it and generates (scripts/test-addon-zip.sh, run inside the root).
# Needs root (debootstrap, chroot, mount) and Debian's mirror the first time; without them it
# prints "test-addon-bundle: SKIPPED: <why>" and exits 0. Any failure after that is exit 1.
#   scripts/test-addon-bundle.sh [ZIP_OUT]     (default out/sinc_blender-self-contained.zip)
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
CACHE="${SINC_CLEAN_ROOT_CACHE:-$HERE/build/clean-bookworm}"
R="$CACHE/root"
MIRROR="${SINC_DEBIAN_MIRROR:-http://deb.debian.org/debian}"
ZIP="$(realpath -m "${1:-$HERE/out/sinc_blender-self-contained.zip}")"
skip() { echo "test-addon-bundle: SKIPPED: $*" >&2; exit 0; }
say() { echo "test-addon-bundle: $*" >&2; }
fail() { echo "test-addon-bundle: FAILED: $*" >&2; exit 1; }

[ "$(id -u)" = 0 ] || skip "needs root (debootstrap, chroot, mount)"
command -v patchelf >/dev/null || apt-get install -y -q patchelf >/dev/null 2>&1 || skip "patchelf is missing and apt-get could not install it"
module=$(cd "$HERE/python/sinc" && ls _native.cpython-311-*.so 2>/dev/null | head -1) || true
[ -n "$module" ] || fail "python/sinc/_native.cpython-311-*.so is missing: run 'make build' first"
say "building the self-contained zip"
SINC_NATIVE_MODULE="$HERE/python/sinc/$module" bash "$HERE/scripts/build-addon.sh" --self-contained "$ZIP" ||
  fail "build-addon.sh --self-contained"

PACKAGES="blender python3-numpy"  # numpy takes the reference BLAS (libblas3), not OpenBLAS
. "$HERE/scripts/debian-root.sh"
debian_root bookworm 4 "$PACKAGES"
# What "clean" means, checked rather than assumed.
present=$(chroot "$R" dpkg-query -W -f '${Package}\n' 2>/dev/null | grep -E '^(libtorch|libopenblas|libc10|libdnnl|libsleef)' || true)
[ -z "$present" ] || fail "the clean root has $(echo $present) installed"
[ ! -e "$R/usr/lib/x86_64-linux-gnu/libtorch_cpu.so.1.13" ] || fail "the clean root has libtorch_cpu"

root_bind proc "$R/proc"
root_bind "$HERE" "$R/src"
root_bind "$(dirname "$ZIP")" "$R/zip"
say "Blender $(in_root 'blender -b --version 2>/dev/null | head -1') in the clean root; zip $(du -h "$ZIP" | cut -f1)"
in_root "SINC_DATA_CACHE=/nonexistent bash /src/scripts/test-addon-zip.sh /zip/$(basename "$ZIP")" > "$CACHE/run.log" 2>&1 ||
  { cat "$CACHE/run.log" >&2; fail "install / enable / generate in the clean root"; }
grep -E "^(installed sinc|generated with|libtorch_cpu loaded)" "$CACHE/run.log" >&2
grep -q "libtorch_cpu loaded from \['/tmp/[^']*/vendor/sinc/libs/libtorch_cpu" "$CACHE/run.log" ||
  fail "LibTorch did not come from the zip's libs/ (see $CACHE/run.log)"
say "passed (installed, enabled and generated in a Debian 12 root without LibTorch or OpenBLAS)"
