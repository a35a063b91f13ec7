#!/usr/bin/env bash
# Data-parallel training throughput on this machine (docs/TRAINING.md): one process with a batch
# of B against 2 ranks x B/2 (the same global batch, the same data order), each for M minutes
# from the shipped default's weights with its flags, one compute thread per process. Prints the
# time both took for the same steps, clips/s and the speed-up, and draws both loss curves (by
# step and by wall-clock seconds).
#   scripts/bench-parallel.sh [MINUTES=3] [B=32] [OUT=build/bench-parallel-B]
# Needs the machine otherwise idle (stop other training first: its core is one of the two).
set -euo pipefail
cd "$(dirname "$0")/.."
minutes=${1:-3}
batch=${2:-32}
out=${3:-build/bench-parallel-$batch}
data=${SINC_DATA_CACHE:-build/data-cache}/dataset-20fps.bin
rm -rf "$out"; mkdir -p "$out"
# The default's flags minus its focus (a plain content-balanced epoch keeps the comparison simple).
flags="--text-recon latent --motion-latent mean --crop-from-start --max-crop-seconds 5 --content-floor 400
  --geometric-weight 0.25 --geometric-position-weight 4 --geometric-height-weight 4
  --geometric-root-acceleration-weight 4 --geometric-root-path-weight 1 --geometric-foot-weight 3
  --health-every 0 --checkpoint-minutes 1000 --init-from models/default/model.sinc --max-minutes $minutes"
build/sinc-train --data "$data" --out "$out/one-rank" --batch-size $batch $flags 2> "$out/one-rank.log"
scripts/train-parallel.sh 2 --data "$data" --out "$out/two-ranks" --batch-size $((batch / 2)) $flags 2> "$out/two-ranks.log"
build/sinc-train --plot-only --out "$out/one-rank" --compare "$out/two-ranks" 2>/dev/null
python3 - "$out" "$batch" <<'PY'
import json, sys
out, batch = sys.argv[1], int(sys.argv[2])
def steps(run):
    return {s["step"]: s for s in (json.loads(l) for l in open(f"{out}/{run}/train.jsonl")) if s.get("type") == "step"}
one, two = steps("one-rank"), steps("two-ranks")
common = sorted(set(one) & set(two))
first, last = common[0], common[-1]  # the same batches on both sides; the first logged step's warm-up left out
t_one = one[last]["elapsed_s"] - one[first]["elapsed_s"]
t_two = two[last]["elapsed_s"] - two[first]["elapsed_s"]
clips = (last - first) * batch
worst = max(abs(one[s]["loss"]["total"] - two[s]["loss"]["total"]) / abs(one[s]["loss"]["total"]) for s in common)
print(f"| run (global batch {batch}) | steps {first}-{last}: seconds | clips/s |")
print("|---|---|---|")
print(f"| 1 process, batch {batch} | {t_one:.1f} | {clips / t_one:.1f} |")
print(f"| 2 ranks x batch {batch // 2} | {t_two:.1f} | {clips / t_two:.1f} |")
print(f"speed-up {t_one / t_two:.2f}x; logged losses at the {len(common)} common steps agree within {worst:.1e} relative")
print(f"loss curves: {out}/one-rank/loss-comparison.png")
PY
