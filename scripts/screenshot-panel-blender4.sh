#!/usr/bin/env bash
# The README's Blender 4.3 panel screenshot: scripts/screenshot-panel.py under Xvfb inside the
# Debian 13 root of scripts/test-blender4.sh (run that first: it makes the root and builds the
# Python 3.13 native module into python/sinc). Xvfb, xauth and xwd (x11-apps) are added to the
# root if missing. OUT must lie inside the repository (the root sees it as /src).
#   scripts/screenshot-panel-blender4.sh [OUT.png]   (default docs/images/sinc-panel-blender4.png)
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
CACHE="${SINC_BLENDER4_CACHE:-$HERE/build/blender4}"
R="$CACHE/root"
OUT="${1:-$HERE/docs/images/sinc-panel-blender4.png}"
skip() { echo "screenshot-panel-blender4: cannot run: $*" >&2; exit 1; }
say() { echo "screenshot-panel-blender4: $*" >&2; }
OUT="$(realpath -m "$OUT")"
case "$OUT" in "$HERE"/*) OUT="${OUT#"$HERE"/}" ;; *) skip "$OUT is outside the repository $HERE" ;; esac

[ "$(id -u)" = 0 ] || skip "needs root (chroot, mount)"
[ -x "$R/usr/bin/blender" ] || skip "no Blender 4 root in $R: run scripts/test-blender4.sh first"
ls "$HERE"/python/sinc/_native.cpython-313-*.so >/dev/null 2>&1 || skip "no Python 3.13 module: run scripts/test-blender4.sh first"
. "$HERE/scripts/debian-root.sh"
root_bind proc "$R/proc"
root_bind "$HERE" "$R/src"
in_root "command -v xvfb-run >/dev/null && command -v xwd >/dev/null || DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends xvfb xauth x11-apps >/dev/null" ||
  skip "apt-get install xvfb xauth x11-apps in the root failed (network?)"
mkdir -p "$(dirname "$HERE/$OUT")"
in_root "set -e; mkdir -p /tmp/sinc-home; cd /tmp
  blender -b --factory-startup --python-expr \"import bpy; bpy.ops.wm.save_as_mainfile(filepath='/tmp/empty.blend')\" >/dev/null
  xvfb-run -a -s '-screen 0 1600x900x24' blender --factory-startup /tmp/empty.blend \
    --python /src/scripts/screenshot-panel.py -- /src/$OUT" >&2
[ -s "$HERE/$OUT" ] || skip "Blender wrote no screenshot"
say "wrote $OUT ($(in_root 'blender -b --version 2>/dev/null | head -1'))"
