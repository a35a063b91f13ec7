#!/usr/bin/env python3
"""How much of the pelvis' tilt does a model's autoencoder keep?

For each content's real clips (first 5 s, up to --max-clips a split), the largest angle the
pelvis' up axis tilts away from where it pointed in the first frame: on the real clip and on its
reconstruction (`sinc.reconstruct`). A bow is mostly this tilt (the hips flex as much, the legs
stay upright), and so are putting something on the floor and a throw's follow-through.

    PYTHONPATH=python /usr/bin/python3 scripts/pelvis-tilt.py [--model M.sinc] \
        [--contents bow,depositFloorR,squat1Reps,throwBasketball,grabHighR] [--json out.json]

--feature-spread also prints the spread (std over the train clips' frames) of the root's 6D
rotation channels against the other joints' (the model's features, heading frame): how much a
tilt error weighs in the normalised reconstruction loss, against the same angle at a joint.
"""
import argparse
import json
import os
import sys

import numpy as np

import sinc
from sinc import coverage


def axis_angle_matrix(aa: np.ndarray) -> np.ndarray:
    angle = np.linalg.norm(aa)
    if angle < 1e-9:
        return np.eye(3)
    k = aa / angle
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def largest_tilt_degrees(motion) -> float:
    """The largest angle between the pelvis' up axis (SMPL rest +Y) and its first frame's."""
    poses = np.asarray(motion.poses).reshape(motion.frames, -1, 3)
    ups = np.array([axis_angle_matrix(p[0]) @ np.array([0.0, 1.0, 0.0]) for p in poses])
    return float(np.degrees(np.arccos(np.clip(ups @ ups[0], -1.0, 1.0))).max())


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default=None, help="checkpoint (default: the shipped model)")
    ap.add_argument("--data", default=os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"),
                                                   "dataset-20fps.bin"))
    ap.add_argument("--contents", default="bow,depositFloorR,squat1Reps,throwBasketball,grabHighR")
    ap.add_argument("--max-clips", type=int, default=8)
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--json", help="write the figures here")
    ap.add_argument("--feature-spread", action="store_true", help="also the root's and the joints' 6D channel spread")
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    model = sinc.load_model(args.model)
    rows = []
    for content in [c for c in args.contents.split(",") if c]:
        for split in ("train", "test"):
            clips = [c for c in sinc.dataset_clips(args.data, split=split) if c["content"] == content]
            real, recon = [], []
            for c in clips[:args.max_clips]:
                m = coverage.first_seconds(c["motion"], model.fps, args.seconds)
                real.append(largest_tilt_degrees(m))
                recon.append(largest_tilt_degrees(sinc.reconstruct(m, model)))
            if not real:
                continue
            rows.append({"content": content, "split": split, "clips": len(real), "real_median": float(np.median(real)),
                         "reconstructed_median": float(np.median(recon)),
                         "real": [round(v, 1) for v in real], "reconstructed": [round(v, 1) for v in recon]})
            print(f"{content:16s} {split:5s} largest pelvis tilt (deg): real median {np.median(real):5.1f}, "
                  f"reconstructed {np.median(recon):5.1f}   "
                  + " ".join(f"{a:.0f}/{b:.0f}" for a, b in zip(real, recon)), flush=True)
    spread = None
    if args.feature_spread:
        frames = []
        for c in sinc.dataset_clips(args.data, split="train"):
            m = c["motion"] if abs(c["motion"].fps - model.fps) < 1e-6 else sinc.resample(c["motion"], model.fps)
            frames.append(np.asarray(sinc._native.motion_to_features(m, "heading")).reshape(m.frames, -1))
        std = np.concatenate(frames).std(0)
        spread = {"root_6d": [round(float(v), 3) for v in std[3:9]], "joints_6d_median": round(float(np.median(std[9:])), 3)}
        print(f"6D channel spread over the train frames: root {spread['root_6d']}, "
              f"the other joints' median {spread['joints_6d_median']}")
    if args.json:
        os.makedirs(os.path.dirname(args.json) or ".", exist_ok=True)
        with open(args.json, "w") as f:
            json.dump({"model": args.model or "default", "rows": rows, "feature_spread": spread}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
