#!/usr/bin/env bash
# Trains every model of the paper's Tables 2 and 3 (docs/RESULTS.md) with the objective of the
# shipped default (docs/GAIT.md: text fitted to its clips' latents, z = mu, crops from the
# start, geometric losses, walks backwards / in circles and looped gaits, locomotion
# oversampled) and the same budget for each row; only the paper's variable differs.
#
#   scripts/train-ablations.sh [ROW ...]   rows: single-only p05 p10 random p05-text-pe (default: all)
#
# Protocol, the same for every row:
#   0. stage 1 (shared, trained once): a motion autoencoder on locomotion clips only (text off),
#      STAGE1_EPOCHS epochs from scratch; gait appears there (docs/GAIT.md section 2);
#   1. the row's VAE: from stage 1 (--init-from), EPOCHS epochs over all train clips;
#   2. the row's latent prior (sinc-train-prior, PRIOR_STEPS steps) with the row's pairing;
#   3. OUT/ROW/model.sinc = VAE + prior (what scripts/eval-ablations.sh scores).
# Every stage resumes from OUT/ROW/resume.* when present (so a row continues across sessions and
# machines from committed state) and is skipped when its output is already complete.
# Environment: BUILD (default build), OUT (default models/ablations, committed), EPOCHS (10),
# STAGE1_EPOCHS (14: 1,344 steps), PRIOR_STEPS (12000), SEED (0), SINC_DATA_CACHE, SESSION_MINUTES (0 = no
# limit: else the script stops cleanly, resume state saved, once that much wall time is used,
# and starts no prior with less than PRIOR_MINUTES (10) left). One core per training
# (OMP/OpenBLAS threads 1, SPEC §7); rows run one after another.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
OUT=${OUT:-models/ablations}
EPOCHS=${EPOCHS:-10}
STAGE1_EPOCHS=${STAGE1_EPOCHS:-14}
PRIOR_STEPS=${PRIOR_STEPS:-12000}
SEED=${SEED:-0}
SESSION_MINUTES=${SESSION_MINUTES:-0}
PRIOR_MINUTES=${PRIOR_MINUTES:-10}
START=$(date +%s)
DATA=${SINC_DATA_CACHE:-build/data-cache}/dataset-20fps.bin
EXCLUDE=models/unseen-pairs.txt
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
for tool in sinc-train sinc-train-prior; do
  [ -x "$BUILD/$tool" ] || { echo "no $BUILD/$tool: build first (make build)" >&2; exit 1; }
done
[ -f "$DATA" ] || { echo "no $DATA: build the dataset first (make data)" >&2; exit 1; }

# The shipped default's objective (models/default/README.md, docs/GAIT.md "After").
LOCO=walk,run,dash,walk-back,walk-left,walk-right,walk-turn-left,walk-turn-right,jogLeftCircle4StepsRstart,sneak2StepsLStart
FOCUS=walk,run:3,dash,walk-back:6,walk-left,walk-right,walk-turn-left,walk-turn-right,jogLeftCircle4StepsRstart,sneak2StepsLStart,walk-circle:4
SHAPE="--motion-latent mean --crop-from-start --max-crop-seconds 5 --batch-size 16 --health-every 300
  --augment-locomotion --loop-gaits 6 --geometric-weight 0.25 --geometric-position-weight 4 --seed $SEED"
OBJECTIVE="--text-recon latent --focus $FOCUS --focus-repeat 2 --exclude-pairs $EXCLUDE $SHAPE"
PRIOR="--hidden 192 --passes 4 --steps $PRIOR_STEPS --guidance 2 --sample-steps 8 --exclude-pairs $EXCLUDE
  --focus $FOCUS --focus-repeat 2 --augment-locomotion --loop-gaits 6 --seed $SEED"

# row -> the paper's variable, for the VAE and for its prior (the only difference between rows)
vae_flags_for() {
  case "$1" in
    single-only) echo "--single-only" ;;                   # rows 1 and 2 (2 = + labeler compositing)
    p05|p05-text-pe) echo "--p-synthetic 0.5" ;;            # SINC, p = 0.5 (the shipped default's recipe)
    p10)         echo "--p-synthetic 1.0" ;;                # SINC, p = 1.0
    random)      echo "--p-synthetic 0.5 --random-compose" ;;  # random part sets
    *) echo "unknown row '$1' (rows: single-only p05 p10 random p05-text-pe)" >&2; return 1 ;;
  esac
}
prior_flags_for() {
  case "$1" in
    single-only) echo "--p-synthetic 0" ;;
    p05|p05-text-pe) echo "--p-synthetic 0.5" ;;
    p10)         echo "--p-synthetic 1.0" ;;
    random)      echo "--p-synthetic 0.5 --random-compose" ;;
  esac
}
# row -> architecture: the default config, except the text-side positional encoding (SPEC §4).
config_for() {
  if [ "$1" = p05-text-pe ]; then
    printf 'name default-text-pe\ntext_positional_encoding 1\ncontact_outputs 4\n' > "$OUT/text-pe.config"
    echo "$OUT/text-pe.config"
  else
    echo default
  fi
}

# Did the training in DIR finish EPOCHS epochs? (resume.state: "epoch N ...", the next epoch)
finished() {
  [ -f "$1/resume.state" ] && [ "$(awk '$1 == "epoch" {print $2}' "$1/resume.state")" -ge "$2" ]
}

# Minutes of SESSION_MINUTES left (a large number when there is no limit).
minutes_left() {
  if [ "$SESSION_MINUTES" = 0 ]; then echo 100000; return; fi
  echo $(( SESSION_MINUTES - ($(date +%s) - START) / 60 ))
}

# train DIR EPOCHS FLAGS...: one sinc-train, resumed when DIR holds a resume state; exits the
# script when the session's time ran out first (the state is saved: run the script again).
train() {
  local dir=$1 epochs=$2; shift 2
  mkdir -p "$dir"
  local resume="" left
  [ -f "$dir/resume.state" ] && resume="--resume"
  left=$(minutes_left)
  [ "$left" -gt 0 ] || { echo "$dir: no session time left; run again to continue"; exit 0; }
  [ "$SESSION_MINUTES" = 0 ] && left=0
  # shellcheck disable=SC2068
  "$BUILD/sinc-train" --data "$DATA" --out "$dir" --epochs "$epochs" --max-minutes "$left" $@ $resume \
    >> "$dir/train.log" 2>&1
  finished "$dir" "$epochs" || { echo "$dir: stopped before $epochs epochs (state saved); run again to continue"; exit 0; }
}

ROWS=("$@")
[ ${#ROWS[@]} -gt 0 ] || ROWS=(single-only p05 p10 random p05-text-pe)
for row in "${ROWS[@]}"; do vae_flags_for "$row" > /dev/null; done
mkdir -p "$OUT"

STAGE1="$OUT/stage1"
if ! finished "$STAGE1" "$STAGE1_EPOCHS"; then
  echo "stage1: $STAGE1_EPOCHS epochs of a locomotion autoencoder -> $STAGE1/model.sinc"
  # shellcheck disable=SC2086
  train "$STAGE1" "$STAGE1_EPOCHS" --contents $LOCO --text-recon off $SHAPE
fi

for row in "${ROWS[@]}"; do
  dir="$OUT/$row"
  if ! finished "$dir/vae" "$EPOCHS"; then
    echo "$row: VAE, $EPOCHS epochs from $STAGE1 -> $dir/vae"
    # shellcheck disable=SC2046,SC2086
    train "$dir/vae" "$EPOCHS" --config "$(config_for "$row")" --init-from "$STAGE1/model.sinc" \
      $OBJECTIVE $(vae_flags_for "$row")
  fi
  if [ ! -f "$dir/model.sinc" ] || [ "$dir/vae/model.sinc" -nt "$dir/model.sinc" ]; then
    [ "$(minutes_left)" -ge "$PRIOR_MINUTES" ] || { echo "$row: too little session time for the prior; run again"; exit 0; }
    echo "$row: prior, $PRIOR_STEPS steps -> $dir/model.sinc"
    # shellcheck disable=SC2046,SC2086
    "$BUILD/sinc-train-prior" --model "$dir/vae/model.sinc" --data "$DATA" --out "$dir/model.sinc" \
      --log "$dir/prior.jsonl" $PRIOR $(prior_flags_for "$row") > "$dir/prior.log" 2>&1
  fi
  echo "$row: done ($dir/model.sinc)"
done
