#!/usr/bin/env python3
"""How much turn does a model's autoencoder put into a straight jog?

HDM05's jogs all circle left; training straightens them for "jog forward" (--straight-jogs). A
generated "jog forward" that curves can come from the autoencoder or from the prior. This passes
each straightened circle jog (train and test split) through `sinc.reconstruct` and prints the
hips' signed turn (degrees over the clip, sinc.gait_figures; negative = left) of the real
straightened clip and of its reconstruction. "loop" rows: the same clips as training sees them
(straightened, looped to 6 s by their own gait cycle, straightened again; --straight-jogs
--loop-gaits 6): a 5 s "jog forward" is decoded from latents like these, and a small per-frame
yaw bias that a 2 s clip hides adds up over 6 s.

    PYTHONPATH=python /usr/bin/python3 scripts/reconstruct-jog-turns.py --model M.sinc [--model M2.sinc]
"""
import argparse
import os
import sys

import sinc

LOOP_SECONDS = 6.0  # --loop-gaits 6


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", action="append", help="checkpoint (repeatable; default: the shipped model)")
    ap.add_argument("--data", default=os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"),
                                                   "dataset-20fps.bin"))
    ap.add_argument("--content", default="jogLeftCircle4StepsRstart")
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    for path in args.model or [None]:
        model = sinc.load_model(path)
        for split, loop in (("train", False), ("test", False), ("train", True), ("test", True)):
            real, recon = [], []
            for c in sinc.dataset_clips(args.data, split=split):
                if c["content"] != args.content:
                    continue
                straight = sinc.straightened(c["motion"])
                if loop:
                    straight = sinc.straightened(sinc.looped_gait(straight, LOOP_SECONDS)[0])
                real.append(sinc.gait_figures(straight)["turn_deg"])
                recon.append(sinc.gait_figures(sinc.reconstruct(straight, model))["turn_deg"])
            if not recon:
                continue
            mean_abs = sum(abs(t) for t in recon) / len(recon)
            print(f"{path or 'default'}  {split + (' loop' if loop else ''):10s}  n {len(recon)}  real {' '.join(str(round(t)) for t in real)}  "
                  f"reconstructed {' '.join(str(round(t)) for t in recon)}  (mean |turn| {mean_abs:.1f} deg)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
