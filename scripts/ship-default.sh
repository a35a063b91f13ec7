#!/usr/bin/env bash
# Measures a trained checkpoint the way docs/GAIT.md and docs/RESULTS.md report the shipped
# default, and installs it as models/default (weights, resume state, logs, strips, render).
#   scripts/ship-default.sh TRAIN_DIR [TEMPERATURE]
# TEMPERATURE (default: chosen by the sweep below) is stored in the model as sample_temperature.
set -euo pipefail
cd "$(dirname "$0")/.."
SRC=$1
PY="env PYTHONPATH=python /usr/bin/python3"
DATA=${SINC_DATA_CACHE:-build/data-cache}/dataset-20fps.bin
OUT=docs/results/gait
mkdir -p "$OUT" models/default
# 1. sampling noise scale: gait of the walking prompts at each temperature
for t in 0 0.3 0.6 1.0; do
  $PY scripts/gait.py --model "$SRC/model.sinc" --samples 3 --temperature $t \
    --prompts "walk forward;run forward;walk backwards;walk in a circle" --json "$OUT/temperature-$t.json" \
    | grep -v "\[foot lock\]" | sed "s/^/T=$t /"
done
T=${2:-$($PY - <<'PY'
import json
best = max((0, 0.3, 0.6, 1.0), key=lambda t: sum(r["thigh_swing_deg"] for k, r in json.load(open(f"docs/results/gait/temperature-{t}.json"))["rows"].items() if "real" not in k and "foot lock" not in k))
print(best)
PY
)}
echo "sample_temperature $T"
# 2. install: weights with the temperature, resume state, logs
$PY - "$SRC/model.sinc" models/default/model.sinc "$T" <<'PY'
import sys, sinc
m = sinc.load_model(sys.argv[1]); m.set_sample_temperature(float(sys.argv[3])); m.save(sys.argv[2])
PY
for f in resume.optim resume.rng resume.state train.jsonl config.txt; do cp "$SRC/$f" models/default/; done
build/sinc-train --plot-only --out models/default
# 3. gait table, evaluation with the committed evaluator, strips, a Blender render
$PY scripts/gait.py --json "$OUT/shipped-after.json"
build/sinc-eval --model models/default/model.sinc --data "$DATA" --set all --seed 0 \
  --unseen-pairs models/unseen-pairs.txt --json docs/results/default-2026-12-16b.json
for p in "walk forward" "run forward" "walk backwards" "walk forward|wave with the right hand"; do
  IFS='|' read -ra acts <<< "$p"
  name=$(echo "$p" | tr ' |' '_+')
  $PY -m sinc generate "${acts[@]}" --seconds 5 --seed 0 --png "models/default/strip-$name.png" --out /tmp/ship-$name.npz >/dev/null
done
blender -b --python addon/batch.py -- --action "walk forward" --action "wave with the right hand" --seconds 5 \
  --out /tmp/ship-walk-wave.blend --render models/default/render-walk-wave.png > /dev/null 2>&1 || echo "render failed"
