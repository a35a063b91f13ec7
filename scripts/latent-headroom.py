#!/usr/bin/env python3
"""Is it the encoder or the decoder? What the decoder makes of a clip when its latent is fitted.

For each content's real clips (first 5 s, up to --max-clips a split) the family's kinematic
signature (sinc.coverage) of
  - the real clip,
  - its reconstruction (`sinc.reconstruct`: the motion encoder's mean, decoded),
  - the decoder at a latent fitted, from that mean, to the training's own reconstruction loss
    (smooth-L1 of the normalised features; `fit_latent(motion=...)`): the best the decoder does on
    the loss it was trained with, so the encoder's share of the gap,
  - the decoder at a latent fitted to the clip's joint positions (every joint, pelvis-relative,
    and the pelvis' ground track): whether the decoder can make the motion at all,
with the feature loss of each. A signature the joint fit reaches and the feature fit does not is
one the loss does not ask for; one the feature fit reaches and the encoder does not is the
encoder's (an amortisation gap).

    PYTHONPATH=python /usr/bin/python3 scripts/latent-headroom.py [--model M.sinc] \
        [--contents bow,throwBasketball,grabHighR] [--split test] [--iterations 100] [--json out.json]
"""
import argparse
import json
import os
import sys

import numpy as np

import sinc
from sinc import _native, coverage

DEFAULT_CONTENTS = "bow,throwBasketball,grabHighR,kickLFront1Reps,dance,depositFloorR,hopBothLegs1hops"


def fit(model, z0, frames, iterations, **constraints):
    out = _native.fit_latent(model, z0.astype(np.float32), frames, iterations=iterations, learning_rate=0.05,
                             prior_weight=0.0, **constraints)
    return out["motion"], out["z"]


def feature_loss(model, z, motion):
    """The training's reconstruction term of the decoder at z against the motion."""
    return _native.fit_latent(model, z.astype(np.float32), motion.frames, iterations=0, motion=motion)["losses"][-1]


def joint_constraints(motion):
    p = coverage.positions(_native.canonicalize(motion))  # the decoded motion's frame: pelvis over the origin
    frames = p.shape[0]
    return dict(pelvis_xy=p[:, 0, :2].astype(np.float64), pelvis_weight=np.ones(frames),
                joint_frames=np.repeat(np.arange(frames), 22).astype(np.int32),
                joint_index=np.tile(np.arange(22), frames).astype(np.int32),
                joint_positions=(p - p[:, :1]).reshape(-1, 3).astype(np.float64),
                joint_root_relative=np.ones(frames * 22, bool), joint_weights=np.ones(frames * 22))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default=None)
    ap.add_argument("--data", default=os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"),
                                                   "dataset-20fps.bin"))
    ap.add_argument("--contents", default=DEFAULT_CONTENTS)
    ap.add_argument("--split", choices=("train", "test", "both"), default="test")
    ap.add_argument("--max-clips", type=int, default=12)
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--iterations", type=int, default=100, help="Adam steps of each fit")
    ap.add_argument("--json")
    args = ap.parse_args()
    _native.set_num_threads(1)
    model = sinc.load_model(args.model)
    contents = args.contents.split(",")
    unknown = [c for c in contents if c not in coverage.FAMILY]
    if unknown:
        ap.error(f"--contents: no signature family for {', '.join(unknown)}")
    splits = ("train", "test") if args.split == "both" else (args.split,)
    ways = ("real", "encoder", "feature_fit", "joint_fit")
    rows = []
    for split in splits:
        clips = [c for c in sinc.dataset_clips(args.data, split=split) if c["content"] in contents]
        for content in contents:
            picked = [c for c in clips if c["content"] == content][:args.max_clips]
            per = {w: [] for w in ways}
            losses = {w: [] for w in ways[1:]}
            for c in picked:
                m = coverage.first_seconds(c["motion"], model.fps, args.seconds)
                z0 = model.encode_motion([m])[0]
                made = {"real": _native.canonicalize(m), "encoder": model.decode(z0[None], m.frames)[0]}
                zs = {"encoder": z0}
                made["feature_fit"], zs["feature_fit"] = fit(model, z0, m.frames, args.iterations, motion=m)
                made["joint_fit"], zs["joint_fit"] = fit(model, z0, m.frames, args.iterations, **joint_constraints(m))
                for w in ways:
                    per[w].append(coverage.signature(made[w], content))
                for w in ways[1:]:
                    losses[w].append(feature_loss(model, zs[w], m))
            if not picked:
                continue
            real_shows = [s[2] for s in per["real"]]
            row = {"content": content, "split": split, "clips": len(picked), "family": coverage.FAMILY[content]}
            for w in ways:
                row[w + "_figure_median"] = float(np.median([s[1] for s in per[w]]))
                row[w + "_passes"] = sum(s[2] for s in per[w])
                row[w + "_kept"] = sum(s[2] and r for s, r in zip(per[w], real_shows))
            for w in ways[1:]:
                row[w + "_feature_loss_median"] = float(np.median(losses[w]))
            row["real_shows"] = sum(real_shows)
            rows.append(row)
            print(f"{content:28s} {split:5s} {row['family']:14s} kept of {row['real_shows']:2d}: "
                  f"encoder {row['encoder_kept']:2d}  feature fit {row['feature_fit_kept']:2d}  "
                  f"joint fit {row['joint_fit_kept']:2d} | figure median real {row['real_figure_median']:.2f} "
                  f"enc {row['encoder_figure_median']:.2f} feat {row['feature_fit_figure_median']:.2f} "
                  f"joint {row['joint_fit_figure_median']:.2f} | feature loss enc "
                  f"{row['encoder_feature_loss_median']:.4f} feat {row['feature_fit_feature_loss_median']:.4f} "
                  f"joint {row['joint_fit_feature_loss_median']:.4f}", flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"model": args.model or "default", "iterations": args.iterations, "rows": rows}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
