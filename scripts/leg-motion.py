#!/usr/bin/env python3
"""Do the legs of generated locomotion actually step? A diagnostic for the model (issue 4).

For each prompt it generates motions and measures, beside the same numbers on real clips:
  thigh swing  RMS angle (deg) of the thigh (hip -> knee) around its mean direction, in the
               pelvis frame, mean of both legs: ~20-30 deg for a real walk, ~0 for gliding legs
  knee range   5th-95th percentile range of the knee bend angle (deg), mean of both legs
  speed        mean horizontal pelvis speed (m/s)
  along facing pelvis travel (m) projected on the frame-0 facing direction: negative = backwards
  foot slide   mean horizontal speed (m/s) of the lower of the two foot joints (the stance
               foot): well below the pelvis speed for real steps, equal to it for gliding legs
The "(reconstructed)" rows pass each real clip through the motion encoder and decoder
(sinc.reconstruct): legs that stay flat there are the decoder's, not the text side's.

    PYTHONPATH=python /usr/bin/python3 scripts/leg-motion.py [--model M.sinc] [--samples 4]
        [--json out.json]   (real clips from $SINC_DATA_CACHE, default build/data-cache)
"""
import argparse
import json
import os
import sys

import numpy as np

import sinc

PROMPTS = [
    ["walk forward"],
    ["run forward"],
    ["walk backwards"],
    ["jog in place"],
    ["walk forward", "wave with the right hand"],
    ["run forward", "raise both hands"],
    ["walk backwards", "wave with the left hand"],
]
# Bandai-Namco set 1 takes (retargeted by our loader): the real-motion reference rows
REAL = {
    "walk (real)": "dataset-1_walk_normal_001.bvh",
    "run (real)": "dataset-1_run_normal_001.bvh",
    "walk backwards (real)": "dataset-1_walk-back_normal_001.bvh",
}
J = {name: i for i, name in enumerate(sinc.JOINT_NAMES)}


def _angle(u, v):
    cos = np.sum(u * v, axis=-1) / (np.linalg.norm(u, axis=-1) * np.linalg.norm(v, axis=-1) + 1e-12)
    return np.arccos(np.clip(cos, -1.0, 1.0))


def leg_numbers(motion) -> dict:
    p = sinc.forward_kinematics(motion)  # (T, 22, 3), Z up
    fps = motion.fps
    # pelvis frame per frame: x = right->left hip, z = up, y = forward
    across = p[:, J["left_hip"]] - p[:, J["right_hip"]]
    across[:, 2] = 0
    across /= np.linalg.norm(across, axis=1, keepdims=True) + 1e-12
    up = np.broadcast_to([0.0, 0.0, 1.0], across.shape)
    forward = np.cross(across, up)  # right-handed: left x up points where the body faces
    frame = np.stack([across, forward, up], axis=1)  # rows: world -> pelvis axes
    swing, knee_range = [], []
    for side in ("left", "right"):
        thigh = p[:, J[f"{side}_knee"]] - p[:, J[f"{side}_hip"]]
        shin = p[:, J[f"{side}_ankle"]] - p[:, J[f"{side}_knee"]]
        local = np.einsum("tij,tj->ti", frame, thigh)
        mean_dir = local.mean(axis=0)
        swing.append(np.sqrt(np.mean(_angle(local, mean_dir[None]) ** 2)))
        bend = _angle(thigh, shin)
        knee_range.append(np.percentile(bend, 95) - np.percentile(bend, 5))
    pelvis = p[:, J["pelvis"], :2]
    step = np.linalg.norm(np.diff(pelvis, axis=0), axis=1) * fps
    travel = float(np.dot(pelvis[-1] - pelvis[0], forward[0, :2]))
    feet = p[:, [J["left_foot"], J["right_foot"]]]
    speed = np.linalg.norm(np.diff(feet[:, :, :2], axis=0), axis=2) * fps  # (T-1, 2)
    stance = np.argmin(feet[1:, :, 2], axis=1)  # the lower foot carries the body
    return {
        "thigh_swing_deg": float(np.degrees(np.mean(swing))),
        "knee_range_deg": float(np.degrees(np.mean(knee_range))),
        "speed_m_s": float(step.mean()),
        "along_facing_m": travel,
        "foot_slide_m_s": float(speed[np.arange(len(stance)), stance].mean()),
        "seconds": motion.frames / fps,
    }


def mean_of(rows):
    return {k: float(np.nanmean([r[k] for r in rows])) for k in rows[0]}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default=None, help="checkpoint (default: the shipped model)")
    ap.add_argument("--samples", type=int, default=4)
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    model = sinc.load_model(args.model)
    results = {}
    cache = os.environ.get("SINC_DATA_CACHE", "build/data-cache")
    base = os.path.join(cache, "bandai-namco-1", "Bandai-Namco-Research-Motiondataset-1", "data")
    for name, file in REAL.items():
        path = os.path.join(base, file)
        if os.path.exists(path):
            real = sinc.load_bvh(path, fps=model.fps)
            real = real.slice(0, min(real.frames, model.config["max_frames"]))
            results[name] = leg_numbers(real)
            # the motion branch: can the decoder reproduce this clip's gait from its latent?
            results[name.replace("(real)", "(reconstructed)")] = leg_numbers(sinc.reconstruct(real, model=model))
    for actions in PROMPTS:
        motions = sinc.generate(actions, seconds=args.seconds, samples=args.samples, seed=args.seed, model=model)
        results[" + ".join(actions)] = mean_of([leg_numbers(m) for m in motions])
        mean_motion = sinc.generate(actions, seconds=args.seconds, model=model, mean=True)[0]
        results[" + ".join(actions) + " (mean z)"] = leg_numbers(mean_motion)
    cols = ["thigh_swing_deg", "knee_range_deg", "speed_m_s", "along_facing_m", "foot_slide_m_s"]
    print("| motion | thigh swing deg | knee range deg | speed m/s | along facing m | foot slide m/s |")
    print("|---|---|---|---|---|---|")
    for name, r in results.items():
        print(f"| {name} | " + " | ".join(f"{r[c]:.2f}" for c in cols) + " |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
