#!/usr/bin/env bash
# Evaluates every row of docs/RESULTS.md Tables A and B with sinc-eval (same sets, seeds, limit).
#   scripts/eval-ablations.sh            -> docs/results/<row>.json + the table rows on stdout
# Environment: BUILD (default build), MODELS (default build/ablations), LIMIT (0 = full sets),
# SEED (default 0), TEMPLATE (and|while, default and), RESULTS (default docs/results).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
MODELS=${MODELS:-build/ablations}
LIMIT=${LIMIT:-0}
SEED=${SEED:-0}
TEMPLATE=${TEMPLATE:-and}
RESULTS=${RESULTS:-docs/results}
DATA=${SINC_DATA_CACHE:-build/data-cache}/dataset-20fps.bin
EVAL="$BUILD/sinc-eval"
EVALUATOR="$MODELS/evaluator/model.sinc"
mkdir -p "$RESULTS"
common=(--evaluator "$EVALUATOR" --data "$DATA" --set all --limit "$LIMIT" --seed "$SEED"
        --template "$TEMPLATE" --unseen-pairs models/unseen-pairs.txt)

echo "== real motions (animator metrics)"
"$EVAL" --real --data "$DATA" --set all --limit "$LIMIT" --seed "$SEED" \
  --unseen-pairs models/unseen-pairs.txt --json "$RESULTS/real.json"
# row name | model folder | method
while read -r row model method; do
  [ -f "$MODELS/$model/model.sinc" ] || { echo "== $row: no $MODELS/$model/model.sinc (train it: scripts/train-ablations.sh $model)"; continue; }
  echo "== $row"
  "$EVAL" --model "$MODELS/$model/model.sinc" --method "$method" "${common[@]}" \
    --json "$RESULTS/$row-$TEMPLATE.json"
done <<'ROWS'
single-action single-only sinc
single-action+compositing single-only compose
sinc-p0.5 p05 sinc
sinc-p1.0 p10 sinc
random-composition random sinc
sinc-p0.5-text-pe p05-text-pe sinc
ROWS
