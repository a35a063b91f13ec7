#!/usr/bin/env bash
# The README's main job: generate "walk in a circle" + "wave with the right hand" with the
# shipped default model and write out/demo.npz, out/demo.bvh, out/demo.png and out/demo.blend.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
out="${1:-out}"
cd "$here"
mkdir -p "$out"
export PYTHONPATH="$here/python${PYTHONPATH:+:$PYTHONPATH}"
py=/usr/bin/python3
if [ ! -f models/default/model.sinc ]; then
  echo "demo: no model yet (models/default/model.sinc missing); train one with 'sinc train'" >&2
  exit 1
fi
"$py" -m sinc generate "walk in a circle" "wave with the right hand" --seconds 5 --seed 0 \
  --out "$out/demo.npz" --bvh "$out/demo.bvh" --png "$out/demo.png"
blender -b --factory-startup --python-exit-code 1 --python addon/batch.py -- \
  --action "walk in a circle" --action "wave with the right hand" --seconds 5 --samples 1 \
  --out "$out/demo.blend"
echo "demo: wrote $out/demo.npz $out/demo.bvh $out/demo.png $out/demo.blend"
