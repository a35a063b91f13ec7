#!/usr/bin/env bash
# Runs the add-on's tests inside Blender (tests/blender, pytest). Extra arguments go to pytest.
#   scripts/run-blender-tests.sh [-k name] [-x]
# Environment: BLENDER (default: blender), SINC_DATA_CACHE (real motions; tests skip without).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BLENDER="${BLENDER:-blender}"
if ! command -v "$BLENDER" >/dev/null 2>&1; then
  echo "run-blender-tests: '$BLENDER' not found; install Blender (Debian: apt-get install blender)" >&2
  exit 1
fi
export SINC_DATA_CACHE="${SINC_DATA_CACHE:-$ROOT/build/data-cache}"
# A clean user folder: no personal add-ons or startup file leak into the tests.
USER_DIR="$(mktemp -d)"
trap 'rm -rf "$USER_DIR"' EXIT
export BLENDER_USER_SCRIPTS="$USER_DIR/scripts" BLENDER_USER_CONFIG="$USER_DIR/config"
mkdir -p "$BLENDER_USER_SCRIPTS/addons"
ln -s "$ROOT/addon" "$BLENDER_USER_SCRIPTS/addons/sinc_blender"
cd "$ROOT"
exec "$BLENDER" -b --factory-startup --python-exit-code 1 --python tests/blender/run.py -- -q "$@"
