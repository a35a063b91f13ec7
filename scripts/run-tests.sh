#!/usr/bin/env bash
# Runs every test tier and fails when any fails: GoogleTest (ctest), pytest with Debian's
# Python, and the tests inside Blender. Usage: scripts/run-tests.sh BUILD_DIR PYTHON
set -uo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-build}"
python="${2:-/usr/bin/python3}"
cd "$here"
export SINC_DATA_CACHE="${SINC_DATA_CACHE:-$here/$build/data-cache}"
bash scripts/unpack-data.sh "$here/../shared/data" "$SINC_DATA_CACHE"

status=0
echo "== native tests (ctest) =="
(cd "$build" && ctest --output-on-failure -j 2) || status=1

echo "== python tests (pytest, $python) =="
PYTHONPATH="$here/python" "$python" -m pytest -q tests/python
rc=$?
# pytest exits 5 when it collected nothing: that is a failure of the suite, not a pass.
if [ $rc -ne 0 ]; then status=1; fi

echo "== blender tests =="
if [ -x scripts/run-blender-tests.sh ] || [ -f scripts/run-blender-tests.sh ]; then
  bash scripts/run-blender-tests.sh || status=1
else
  echo "run-tests: scripts/run-blender-tests.sh missing" >&2
  status=1
fi

if [ $status -eq 0 ]; then echo "run-tests: all tiers passed"; else echo "run-tests: FAILURES (see above)"; fi
exit $status
