#!/usr/bin/env bash
# Builds the installable add-on zip: addon/ + blender_manifest.toml + the `sinc` package with
# its native module and the default model as the sub-package vendor/sinc (imported relatively).
#   scripts/build-addon.sh [--self-contained] [OUT_ZIP]     (default out/sinc_blender.zip)
# --self-contained also copies every shared library the native module loads (LibTorch, OpenBLAS
# and theirs; not the C runtime) into vendor/sinc/libs/ (scripts/bundle-native-libs.sh), for a
# Blender on a machine without LibTorch, e.g. an official build (bundled Python 3.11).
# Needs the native module built in-tree first (python/sinc/_native*.so: `make build`), or
# SINC_NATIVE_MODULE=/path/to/_native*.so from another build folder.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SELF_CONTAINED=0
if [ "${1:-}" = --self-contained ]; then SELF_CONTAINED=1; shift; fi
OUT="${1:-$ROOT/out/sinc_blender.zip}"
case "$OUT" in /*) ;; *) OUT="$PWD/$OUT" ;; esac
shopt -s nullglob
if [ -n "${SINC_NATIVE_MODULE:-}" ]; then native=("$SINC_NATIVE_MODULE"); else native=("$ROOT"/python/sinc/_native*.so); fi
if [ ${#native[@]} -eq 0 ]; then
  echo "build-addon: python/sinc/_native*.so is missing; run 'make build' first" >&2
  exit 1
fi
STAGE="$(mktemp -d)"
trap 'rm -rf "$STAGE"' EXIT
PKG="$STAGE/sinc_blender"
mkdir -p "$PKG/vendor/sinc/models"
: > "$PKG/vendor/__init__.py"
cp "$ROOT"/addon/*.py "$PKG/"
cp "$ROOT/blender_manifest.toml" "$PKG/"
cp "$ROOT"/python/sinc/*.py "${native[@]}" "$PKG/vendor/sinc/"
if [ "$SELF_CONTAINED" = 1 ]; then
  [ ${#native[@]} -eq 1 ] || { echo "build-addon: --self-contained takes one native module, found ${#native[@]}" >&2; exit 1; }
  bash "$ROOT/scripts/bundle-native-libs.sh" "$PKG/vendor/sinc/$(basename "${native[0]}")"
fi
models=0
for f in $(cat "$ROOT/models/shipped-files.txt"); do  # the list setup.py ships too
  if [ -f "$ROOT/models/$f" ]; then
    mkdir -p "$(dirname "$PKG/vendor/sinc/models/$f")"
    cp "$ROOT/models/$f" "$PKG/vendor/sinc/models/$f"
    models=$((models + 1))
  fi
done
[ -f "$ROOT/models/default/model.sinc" ] || echo "build-addon: warning: no models/default/model.sinc yet; Generate will say so" >&2
mkdir -p "$(dirname "$OUT")"
rm -f "$OUT"
(cd "$STAGE" && /usr/bin/python3 -m zipfile -c "$OUT" sinc_blender)
echo "build-addon: wrote $OUT ($(du -h "$OUT" | cut -f1), $models model file(s))"
