#!/usr/bin/env bash
# Every figure a model must show before it ships, in one folder: the coverage table, the
# everyday prompts, the gait table, the autoencoder's signatures per content, the evaluator's
# three sets, one-frame trunk flips and the latency of one 5 s sample. About 6 minutes on one core.
#   scripts/evaluate-candidate.sh MODEL.sinc OUT_DIR [LABEL]
set -euo pipefail
cd "$(dirname "$0")/.."
MODEL=$1
OUT=$2
LABEL=${3:-$(basename "$OUT")}
PY="env PYTHONPATH=python /usr/bin/python3"
DATA=${SINC_DATA_CACHE:-build/data-cache}/dataset-20fps.bin
mkdir -p "$OUT"
$PY scripts/coverage.py --model "$MODEL" --label "$LABEL" --json "$OUT/coverage.json" > "$OUT/coverage.md" 2> "$OUT/coverage.log"
$PY scripts/everyday.py --model "$MODEL" --json "$OUT/everyday.json" > "$OUT/everyday.txt" 2>&1
$PY scripts/gait.py --model "$MODEL" --samples 8 --json "$OUT/gait.json" > "$OUT/gait.md" 2>&1
$PY scripts/reconstruct-contents.py --model "$MODEL" --json "$OUT/reconstruct.json" > "$OUT/reconstruct.txt" 2>&1
build/sinc-eval --model "$MODEL" --data "$DATA" --set all --seed 0 --unseen-pairs models/unseen-pairs.txt \
  --json "$OUT/eval.json" > "$OUT/eval.md" 2> "$OUT/eval.log"
build/sinc-bench-inference --model "$MODEL" --repeats 20 > "$OUT/latency.txt" 2>&1
$PY scripts/trunk-flips.py --model "$MODEL" --json "$OUT/trunk-flips.json" > "$OUT/trunk-flips.txt" 2>&1
grep -h "contents with" "$OUT/coverage.md"
tail -n 3 "$OUT/everyday.txt"
cat "$OUT/trunk-flips.txt"
