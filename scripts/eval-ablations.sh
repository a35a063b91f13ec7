#!/usr/bin/env bash
# Scores every row of the paper's Tables 2 and 3 (models trained by scripts/train-ablations.sh)
# with the committed evaluator on the fixed test sets, plus the gait figures of each row.
#   scripts/eval-ablations.sh [ROW ...]   -> RESULTS/<row>-<template>.json, RESULTS/<row>-gait.json,
#                                            RESULTS/strips/<row>/ (worst and best item per set)
# Rows: real single-action single-action+compositing sinc-p0.5 sinc-p1.0 random-composition
# sinc-p0.5-text-pe (default: all whose model exists). Then scripts/results-table.py rewrites
# the tables of docs/RESULTS.md from those files.
# Environment: BUILD (default build), MODELS (default models/ablations), LIMIT (0 = full sets),
# SEED (default 0), TEMPLATE (and|while, default and), RESULTS (default docs/results/ablations),
# EVALUATOR (default models/evaluator/model.sinc), GAIT_SAMPLES (default 8; 0 skips the gait).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
MODELS=${MODELS:-models/ablations}
LIMIT=${LIMIT:-0}
SEED=${SEED:-0}
TEMPLATE=${TEMPLATE:-and}
RESULTS=${RESULTS:-docs/results/ablations}
EVALUATOR=${EVALUATOR:-models/evaluator/model.sinc}
GAIT_SAMPLES=${GAIT_SAMPLES:-8}
DATA=${SINC_DATA_CACHE:-build/data-cache}/dataset-20fps.bin
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
mkdir -p "$RESULTS"
common=(--evaluator "$EVALUATOR" --data "$DATA" --set all --limit "$LIMIT" --seed "$SEED"
        --unseen-pairs models/unseen-pairs.txt)

# row name | model folder | method (the table's rows; "real" scores the references themselves)
ALL_ROWS="real - real
single-action single-only sinc
single-action+compositing single-only compose
sinc-p0.5 p05 sinc
sinc-p1.0 p10 sinc
random-composition random sinc
sinc-p0.5-text-pe p05-text-pe sinc"
WANT=" $* "
while read -r row model method; do
  [ $# -eq 0 ] || [[ "$WANT" == *" $row "* ]] || continue
  if [ "$method" = real ]; then
    echo "== real (the references scored as motions)"
    "$BUILD/sinc-eval" --baseline reference "${common[@]}" --json "$RESULTS/real.json"
    continue
  fi
  [ -f "$MODELS/$model/model.sinc" ] || { echo "== $row: no $MODELS/$model/model.sinc (scripts/train-ablations.sh $model)"; continue; }
  echo "== $row"
  # (+ the worst and best item of each set as PNG strips, generated beside reference)
  "$BUILD/sinc-eval" --model "$MODELS/$model/model.sinc" --method "$method" --template "$TEMPLATE" "${common[@]}" \
    --json "$RESULTS/$row-$TEMPLATE.json" --strips "$RESULTS/strips/$row" --strips-count 1
  # The gait of each trained model once (the compositing row's legs are the single-action row's).
  if [ "$GAIT_SAMPLES" -gt 0 ] && [ "$method" != compose ]; then
    PYTHONPATH=python /usr/bin/python3 scripts/gait.py --model "$MODELS/$model/model.sinc" \
      --samples "$GAIT_SAMPLES" --json "$RESULTS/$row-gait.json" > "$RESULTS/$row-gait.txt"
  fi
done <<< "$ALL_ROWS"
