#!/usr/bin/env bash
# Trains the latent prior of a trained VAE run by the default's recipe, installs it as
# models/default (weights with the prior, the run's resume state, flags and logs), and redraws
# what models/default/README.md and docs/COVERAGE.md show of it: the loss curve, the strips, a
# Blender render, the coverage table, the everyday prompts and the gait table.
#   scripts/ship-default.sh RUN_DIR
# RUN_DIR holds a sinc-train run (model.sinc, resume.*, train.jsonl, config.txt, flags.txt).
# With SKIP_PRIOR=1 an existing RUN_DIR/model-prior.sinc (the same recipe) is used. PRIOR_SEED
# sets the prior's seed (default 0). About 25 minutes on one core (the prior 5, coverage 3).
# Measure a candidate before shipping it: scripts/evaluate-candidate.sh.
# Until 2026-12-22 this script took PRIOR_STEPS GUIDANCE SAMPLE_STEPS and FOCUS, HIDDEN and
# LOOP_GAITS (the older commands in docs/GAIT-HISTORY.md and models/default/README.md): that
# version is `git show d83f36e:scripts/ship-default.sh`.
set -euo pipefail
cd "$(dirname "$0")/.."
SRC=$1
PY="env PYTHONPATH=python /usr/bin/python3"
DEFAULT=models/default
# 1. the latent prior over the frozen VAE, by the default's recipe
[ "${SKIP_PRIOR:-0}" = 1 ] && [ -f "$SRC/model-prior.sinc" ] || scripts/train-default-prior.sh "$SRC" "${PRIOR_SEED:-0}"
# 2. install: weights with the prior, the VAE's resume state, its flags and logs
cp "$SRC/model-prior.sinc" "$DEFAULT/model.sinc"
for f in resume.optim resume.rng resume.state train.jsonl config.txt prior.jsonl flags.txt; do
  [ ! -f "$SRC/$f" ] || [ "$SRC/$f" -ef "$DEFAULT/$f" ] || cp "$SRC/$f" "$DEFAULT/"
done
build/sinc-train --plot-only --out "$DEFAULT"
# 3. the strips and the Blender render the model's README shows
for p in "walk forward" "run forward" "walk backwards" "walk forward|wave with the right hand" \
         "stand still|wave with the left hand" "sit down" "lie down on the floor" "crawl on all fours"; do
  IFS='|' read -ra acts <<< "$p"
  name=$(echo "$p" | tr ' |' '_+')
  $PY -m sinc generate "${acts[@]}" --seconds 5 --seed 0 --png "$DEFAULT/strip-$name.png" --out "/tmp/ship-$name.npz" >/dev/null
done
blender -b --python addon/batch.py -- --action "walk in a circle" --action "wave with the right hand" --seconds 5 \
  --samples 3 --out /tmp/ship-walk-wave.blend --render "$DEFAULT/render-walk-wave.png" > /dev/null 2>&1 || echo "render failed"
# 4. the tables docs/COVERAGE.md and README's known limits quote
$PY scripts/coverage.py --model "$DEFAULT/model.sinc" --label default --update docs/COVERAGE.md \
  --json docs/results/coverage/default.json | grep "contents with"
$PY scripts/everyday.py --model "$DEFAULT/model.sinc" --json docs/results/coverage/everyday-default.json | tail -n 3
$PY scripts/gait.py --model "$DEFAULT/model.sinc" --samples 8 --json "docs/results/gait/shipped-$(date +%F).json" > /dev/null
echo "shipped $SRC; now update models/default/README.md, README's known limits and docs/COVERAGE.md"
