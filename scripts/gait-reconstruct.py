#!/usr/bin/env python3
"""What can the model's autoencoder represent of real gait? Real test-split takes (first 5 s)
through the motion encoder (latent mean) and decoder, with the gait figures of scripts/gait.py
for the real take and its reconstruction. A reconstruction that swings less than the real take
says the VAE lost the gait; one that swings fully while generated motion does not says the
text side (the prior) is the limit. "walk-circle" rows: the test walks bent onto a 75 °/s circle
(sinc.bent_onto_circle, as training makes its circles); "jog-straight" rows: the test split's
circle jogs straightened (sinc.straightened, as --straight-jogs makes the training's "jog");
"jog-loop" rows: the *training* split's jogs as training sees them (straightened, looped to 6 s
by their own gait cycle and straightened again, as --straight-jogs --loop-gaits 6 make them).
Each gait cell: thigh swing / cadence / stance slip / mean pelvis speed (m/s).
The last column is the root's path: the reconstruction's mean ground-velocity error (m/s) and its
mean "crab" error (the angle between the pelvis' velocity and the body's facing, reconstruction
against real, degrees) while the real pelvis moves faster than 0.3 m/s; a body whose path drifts
sideways against its facing slides its stance foot.

    PYTHONPATH=python /usr/bin/python3 scripts/gait-reconstruct.py [--model M.sinc ...] [--takes 8]
"""
import argparse
import os
import sys

import numpy as np

import sinc

CONTENTS = ["walk", "run", "walk-back", "walk-circle", "jog-straight", "jog-loop"]
# made gaits: the real content they are made from
SOURCE_CONTENT = {"walk-circle": "walk", "jog-straight": "jogLeftCircle4StepsRstart",
                  "jog-loop": "jogLeftCircle4StepsRstart"}
SPLIT = {"jog-loop": "train"}  # the rest: the test split
LOOP_SECONDS = 6.0
# "walk-circle": the test walks bent onto a circle at this rate, as --augment-locomotion makes them
CIRCLE_DEGREES_PER_SECOND = 75.0
FIGURES = ["thigh_swing_deg", "cadence", "stance_slip", "pelvis_speed"]


def root_path_errors(real, reconstructed):
    """(mean ground-velocity error m/s, mean crab-angle error degrees) of the reconstruction,
    both motions canonical (the reconstruction is decoded in the canonical frame)."""
    def velocity_and_crab(m):
        v = np.diff(np.asarray(m.trans)[:, :2], axis=0) * m.fps
        crab = np.angle(np.exp(1j * (np.arctan2(v[:, 1], v[:, 0]) - sinc.facing_headings(m)[1:])))
        return v, crab
    v_real, crab_real = velocity_and_crab(real)
    v_rec, crab_rec = velocity_and_crab(reconstructed)
    moving = np.linalg.norm(v_real, axis=1) > 0.3
    if not moving.any():
        return float("nan"), float("nan")
    crab_error = np.abs(np.angle(np.exp(1j * (crab_rec - crab_real))))[moving]
    return float(np.linalg.norm(v_real - v_rec, axis=1)[moving].mean()), float(np.degrees(crab_error).mean())


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", action="append", default=None, help="checkpoint(s) (default: the shipped model)")
    ap.add_argument("--takes", type=int, default=8, help="test takes per content")
    ap.add_argument("--seconds", type=float, default=5.0, help="length of each take used")
    ap.add_argument("--data", default=os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"),
                                                   "dataset-20fps.bin"))
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    print("| model | content | real swing ° / cadence / slip / m/s | reconstructed swing ° / cadence / slip / m/s "
          "| root velocity error m/s / crab error ° |")
    print("|---|---|---|---|---|")
    for model_path in args.model or [None]:
        model = sinc.load_model(model_path)
        path_name = model_path or "default"
        for content in CONTENTS:
            source = SOURCE_CONTENT.get(content, content)
            clips = sinc.dataset_clips(args.data, split=SPLIT.get(content, "test"), contents=[source])[:args.takes]
            real, rec, path = [], [], []
            for c in clips:
                motion = sinc.resample(c["motion"], model.fps)
                if content == "jog-loop":
                    motion = sinc.straightened(sinc.looped_gait(sinc.straightened(motion), LOOP_SECONDS)[0])
                frames = min(motion.frames, int(round(args.seconds * model.fps)))
                motion = motion.slice(0, frames)
                if content == "walk-circle":
                    motion = sinc.bent_onto_circle(motion, CIRCLE_DEGREES_PER_SECOND)
                elif content == "jog-straight":
                    motion = sinc.straightened(motion)
                motion = sinc.canonicalize(motion)
                reconstructed = sinc.reconstruct(motion, model)
                real.append(sinc.gait_figures(motion))
                rec.append(sinc.gait_figures(reconstructed))
                path.append(root_path_errors(motion, reconstructed))
            if not clips:
                continue
            cell = lambda rows: " / ".join(f"{np.nanmean([r[k] for r in rows]):.2f}" for k in FIGURES)
            velocity_error, crab_error = np.nanmean(np.array(path), axis=0)
            print(f"| {path_name} | {content} ({len(clips)}) | {cell(real)} | {cell(rec)} "
                  f"| {velocity_error:.3f} / {crab_error:.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
