#!/usr/bin/env python3
"""What can the model's autoencoder represent of real gait? Real test-split takes (first 5 s)
through the motion encoder (latent mean) and decoder, with the gait figures of scripts/gait.py
for the real take and its reconstruction. A reconstruction that swings less than the real take
says the VAE lost the gait; one that swings fully while generated motion does not says the
text side (the prior) is the limit. "walk-circle" rows: the test walks bent onto a 75 °/s circle
(sinc.bent_onto_circle, as training makes its circles); "jog-straight" rows: the test split's
circle jogs straightened (sinc.straightened, as --straight-jogs makes the training's "jog").

    PYTHONPATH=python /usr/bin/python3 scripts/gait-reconstruct.py [--model M.sinc ...] [--takes 8]
"""
import argparse
import os
import sys

import numpy as np

import sinc

CONTENTS = ["walk", "run", "walk-back", "walk-circle", "jog-straight"]
# made gaits: the real content they are made from
SOURCE_CONTENT = {"walk-circle": "walk", "jog-straight": "jogLeftCircle4StepsRstart"}
# "walk-circle": the test walks bent onto a circle at this rate, as --augment-locomotion makes them
CIRCLE_DEGREES_PER_SECOND = 75.0
FIGURES = ["thigh_swing_deg", "cadence", "stance_slip"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", action="append", default=None, help="checkpoint(s) (default: the shipped model)")
    ap.add_argument("--takes", type=int, default=8, help="test takes per content")
    ap.add_argument("--seconds", type=float, default=5.0, help="length of each take used")
    ap.add_argument("--data", default=os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"),
                                                   "dataset-20fps.bin"))
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    print("| model | content | real swing ° / cadence / slip | reconstructed swing ° / cadence / slip |")
    print("|---|---|---|---|")
    for path in args.model or [None]:
        model = sinc.load_model(path)
        for content in CONTENTS:
            source = SOURCE_CONTENT.get(content, content)
            clips = sinc.dataset_clips(args.data, split="test", contents=[source])[:args.takes]
            real, rec = [], []
            for c in clips:
                motion = sinc.resample(c["motion"], model.fps)
                frames = min(motion.frames, int(round(args.seconds * model.fps)))
                motion = motion.slice(0, frames)
                if content == "walk-circle":
                    motion = sinc.bent_onto_circle(motion, CIRCLE_DEGREES_PER_SECOND)
                elif content == "jog-straight":
                    motion = sinc.straightened(motion)
                real.append(sinc.gait_figures(motion))
                rec.append(sinc.gait_figures(sinc.reconstruct(motion, model)))
            if not clips:
                continue
            cell = lambda rows: " / ".join(f"{np.nanmean([r[k] for r in rows]):.2f}" for k in FIGURES)
            print(f"| {path or 'default'} | {content} ({len(clips)}) | {cell(real)} | {cell(rec)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
