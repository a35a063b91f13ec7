#!/usr/bin/env bash
# Trains the latent prior of a trained VAE checkpoint, measures it the way docs/GAIT.md and
# docs/RESULTS.md report the shipped default, and installs it as models/default (weights with
# the prior, the VAE's resume state when TRAIN_DIR has one, logs, strips, render).
#   scripts/ship-default.sh TRAIN_DIR [PRIOR_STEPS] [GUIDANCE] [SAMPLE_STEPS]
# With SKIP_PRIOR=1 an existing TRAIN_DIR/model-prior.sinc (trained with the same flags) is used.
# FOCUS overrides the prior's --focus list (default: LOCO below, each twice per pass); HIDDEN its
# width (default 384); LOOP_GAITS its --loop-gaits seconds (default: none).
# TRAIN_DIR may be models/default itself (a new prior over the shipped VAE: the prior in
# model.sinc is replaced).
set -euo pipefail
cd "$(dirname "$0")/.."
SRC=$1
STEPS=${2:-6000}
GUIDANCE=${3:-2}
SAMPLE_STEPS=${4:-16}
PY="env PYTHONPATH=python /usr/bin/python3"
DATA=${SINC_DATA_CACHE:-build/data-cache}/dataset-20fps.bin
OUT=docs/results/gait
LOCO=walk,run,dash,walk-back,walk-left,walk-right,walk-turn-left,walk-turn-right,jogLeftCircle4StepsRstart,sneak2StepsLStart,walk-circle
mkdir -p "$OUT" models/default
# 1. the latent prior over the VAE (frozen), crops and pairs as the VAE's last stage saw them
# (walks backwards / in a circle made from the walks, as the VAE's training had them)
[ "${SKIP_PRIOR:-0}" = 1 ] && [ -f "$SRC/model-prior.sinc" ] ||
build/sinc-train-prior --model "$SRC/model.sinc" --data "$DATA" --out "$SRC/model-prior.sinc" --log "$SRC/prior.jsonl" \
  --hidden "${HIDDEN:-384}" --passes 4 --steps "$STEPS" --guidance "$GUIDANCE" --sample-steps "$SAMPLE_STEPS" \
  --exclude-pairs models/unseen-pairs.txt --focus "${FOCUS:-$LOCO}" --focus-repeat 2 --augment-locomotion \
  ${LOOP_GAITS:+--loop-gaits "$LOOP_GAITS"}
# 2. install: weights with the prior, the VAE's resume state, logs
cp "$SRC/model-prior.sinc" models/default/model.sinc
for f in resume.optim resume.rng resume.state train.jsonl config.txt prior.jsonl; do
  [ ! -f "$SRC/$f" ] || [ "$SRC/$f" -ef "models/default/$f" ] || cp "$SRC/$f" models/default/
done
build/sinc-train --plot-only --out models/default
# 3. gait table, evaluation with the committed evaluator, strips, a Blender render
$PY scripts/gait.py --samples 8 --json "$OUT/shipped-after.json"
build/sinc-eval --model models/default/model.sinc --data "$DATA" --set all --seed 0 \
  --unseen-pairs models/unseen-pairs.txt --json docs/results/evaluator-2026-12-16/default-prior-sinc.json
for p in "walk forward" "run forward" "walk backwards" "walk forward|wave with the right hand"; do
  IFS='|' read -ra acts <<< "$p"
  name=$(echo "$p" | tr ' |' '_+')
  $PY -m sinc generate "${acts[@]}" --seconds 5 --seed 0 --png "models/default/strip-$name.png" --out /tmp/ship-$name.npz >/dev/null
done
blender -b --python addon/batch.py -- --action "walk forward" --action "wave with the right hand" --seconds 5 \
  --out /tmp/ship-walk-wave.blend --render models/default/render-walk-wave.png > /dev/null 2>&1 || echo "render failed"
