#!/usr/bin/env bash
# Trains the latent prior of a VAE run by the shipped default's recipe (models/default/focus.txt,
# width 192, 12,000 steps, guidance 3, 8 DDIM steps): RUN_DIR/model.sinc -> RUN_DIR/model-prior.sinc,
# its log RUN_DIR/prior.jsonl. About 5 minutes on one core.
#   scripts/train-default-prior.sh RUN_DIR [SEED]
set -euo pipefail
cd "$(dirname "$0")/.."
SRC=$1
DATA=${SINC_DATA_CACHE:-build/data-cache}/dataset-20fps.bin
build/sinc-train-prior --model "$SRC/model.sinc" --data "$DATA" --out "$SRC/model-prior.sinc" --log "$SRC/prior.jsonl" \
  --hidden 192 --passes 1 --steps 12000 --guidance 3 --sample-steps 8 --batch-size 256 --seed "${2:-0}" \
  --exclude-pairs models/unseen-pairs.txt --focus "$(cat models/default/focus.txt)" --focus-repeat 2 \
  --content-floor 400 --augment-locomotion --loop-gaits 6 --straight-jogs
