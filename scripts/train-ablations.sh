#!/usr/bin/env bash
# Trains every model of the evaluation tables (docs/RESULTS.md) the same way: same config,
# data, wall-clock budget, seed and exclusion list; only the synthetic-pair setting differs.
#   scripts/train-ablations.sh [ROW ...]      rows: evaluator single-only p05 p10 random p05-text-pe
#                                             (default: all but p05-text-pe)
# Environment: BUILD (build dir with sinc-train, default build), MINUTES (wall-clock budget per
# model, default 120), EPOCHS (if set: an epoch budget instead, the same for every row whatever
# the machine's load; MINUTES is then ignored), SEED (default 0), OUT (default build/ablations; not committed), JOBS (parallel trainings,
# default 1: SPEC §7, one core per training), SINC_DATA_CACHE.
# Each run resumes when its folder already holds resume.* (so it can continue across sessions).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
MINUTES=${MINUTES:-120}
EPOCHS=${EPOCHS:-}
BUDGET="--max-minutes $MINUTES"
[ -n "$EPOCHS" ] && BUDGET="--epochs $EPOCHS --max-minutes 0"
SEED=${SEED:-0}
OUT=${OUT:-build/ablations}
JOBS=${JOBS:-1}
DATA=${SINC_DATA_CACHE:-build/data-cache}/dataset-20fps.bin
EXCLUDE=models/unseen-pairs.txt
TRAIN="$BUILD/sinc-train"
[ -x "$TRAIN" ] || { echo "no $TRAIN: build first (cmake --build $BUILD --target sinc-train)" >&2; exit 1; }
[ -f "$DATA" ] || { echo "no $DATA: build the dataset first (make data)" >&2; exit 1; }

# row -> sinc-train flags (the only difference between rows)
flags_for() {
  case "$1" in
    evaluator)   echo "--single-only --seed $((SEED + 1000))" ;;  # the TEMOS-score / retrieval model:
                                                                  # real singles only, its own seed
    single-only) echo "--single-only --seed $SEED" ;;             # rows 1 and 2 (2 = + labeler compositing)
    p05)         echo "--p-synthetic 0.5 --seed $SEED" ;;          # SINC, p = 0.5 (the shipped default's recipe)
    p10)         echo "--p-synthetic 1.0 --seed $SEED" ;;          # SINC, p = 1.0
    random)      echo "--p-synthetic 0.5 --random-compose --seed $SEED" ;;  # random part sets
    p05-text-pe) echo "--p-synthetic 0.5 --seed $SEED" ;;          # p05 + text positional encoding
    *) echo "unknown row '$1'" >&2; return 1 ;;
  esac
}

# row -> architecture: the default config, except the text-side positional encoding that SPEC §4
# asks to measure (a config file overrides only the keys it names).
config_for() {
  if [ "$1" = p05-text-pe ]; then
    printf 'name default-text-pe\ntext_positional_encoding 1\n' > "$OUT/text-pe.config"
    echo "$OUT/text-pe.config"
  else
    echo default
  fi
}

ROWS=("$@")
[ ${#ROWS[@]} -gt 0 ] || ROWS=(evaluator single-only p05 p10 random)
mkdir -p "$OUT"
run_row() {
  local row=$1 dir="$OUT/$1" resume=""
  [ -f "$dir/resume.state" ] && resume="--resume"
  mkdir -p "$dir"
  # shellcheck disable=SC2046,SC2086
  "$TRAIN" --config "$(config_for "$row")" --data "$DATA" --out "$dir" --exclude-pairs "$EXCLUDE" \
    $BUDGET $(flags_for "$row") $resume > "$dir/train.log" 2>&1
  echo "$row: done ($dir/model.sinc)"
}
running=0
for row in "${ROWS[@]}"; do
  flags_for "$row" > /dev/null
  echo "$row: $TRAIN --config $(config_for "$row") --data $DATA --out $OUT/$row --exclude-pairs $EXCLUDE $BUDGET $(flags_for "$row")"
  run_row "$row" &
  running=$((running + 1))
  if [ "$running" -ge "$JOBS" ]; then wait -n; running=$((running - 1)); fi
done
wait
