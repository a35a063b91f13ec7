#!/usr/bin/env python3
"""The lead method of the issue "Control" for paths, measured against the shipped baseline
(docs/CONTROL.md): the sample's latent fitted through the decoder (sinc/latent_fit.h) to the
pelvis track and heading the root warp would give it, then warped the rest of the way and foot
locked with the model's own contacts, against sinc.generate(..., path=) (the warp alone).
Paths of tests/data/control-paths.json that fit one window (LONG_CLIP_SECONDS) at the action's
speed; 3 samples each (seeds 0-2 for the fit, generate's samples for the baseline).

    PYTHONPATH=python /usr/bin/python3 scripts/latent-paths.py [--iterations 40] [--json out.json]
"""
import argparse
import json
import os
import sys
import time
import warnings

import numpy as np

import sinc
from sinc import _native
from sinc.control import rotation_about_z

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ACTIONS = {"walk": ("walk forward", 1.3), "jog": ("jog forward", 1.8)}  # text, m/s the path is timed for


def root_heading(m) -> np.ndarray:
    """(T,) the pelvis' forward axis on the ground (sinc/features.h root_heading), radians."""
    R = sinc.axis_angle_to_matrix(np.asarray(m.poses).reshape(m.frames, -1, 3)[:, 0])
    return np.arctan2(R[:, 1, 2], R[:, 0, 2])


def latent_path(model, text, path, frames, seed, iterations):
    z0 = model.sample_latents(text, frames, 1, seed)[0]
    m0 = model.decode(z0[None], frames)[0]
    warped, _ = _native.follow_path(m0, np.asarray(path, float))
    turn = np.unwrap(sinc.facing_headings(warped) - sinc.facing_headings(m0))
    # The warped pelvis track and heading moved back into the sample's own frame (frame 0 kept).
    jw, j0 = warped.joints(22)[:, 0, :2], m0.joints(22)[:, 0, :2]
    track = (jw - jw[0]) @ rotation_about_z(-turn[0])[:2, :2].T + j0[0]
    fit = _native.fit_latent(model, z0, frames, pelvis_xy=track, pelvis_weight=np.ones(frames),
                             heading=root_heading(m0) + turn - turn[0], heading_weight=np.ones(frames),
                             iterations=iterations, learning_rate=0.01, prior_weight=1.0)
    out, _ = _native.follow_path(fit["motion"], np.asarray(path, float))
    return _native.foot_lock(out, (np.asarray(fit["contacts"]) > 0.5).astype(np.float32))


def figures(motions, path):
    g = [sinc.gait_figures(m) for m in motions]
    return {"slip": float(np.nanmean([x["stance_slip"] for x in g])),
            "swing_deg": float(np.mean([x["thigh_swing_deg"] for x in g])),
            "mean_cm": 100 * float(np.mean([sinc.path_fit(m, path)["mean_m"] for m in motions]))}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--iterations", type=int, default=40)
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    _native.set_num_threads(1)
    warnings.simplefilter("ignore")
    model = sinc.load_model()
    paths = json.load(open(os.path.join(ROOT, "tests", "data", "control-paths.json")))["paths"]
    rows = []
    print("| path | action | s | slip: warp / latent | thigh swing °: warp / latent | pelvis from path cm: warp / latent "
          "| ms per sample: latent |")
    print("|---|---|---|---|---|---|---|")
    for name, path in paths.items():
        length = float(np.linalg.norm(np.diff(np.asarray(path), axis=0), axis=1).sum())
        for label, (text, speed) in ACTIONS.items():
            seconds = max(2.5, length / speed)
            if seconds > _native.LONG_CLIP_SECONDS:
                continue
            frames = int(round(seconds * model.fps))
            base = sinc.generate([text], seconds=frames / model.fps, samples=3, seed=0, model=model, path=path)
            t0 = time.perf_counter()
            fitted = [latent_path(model, text, path, frames, s, args.iterations) for s in range(3)]
            ms = 1000 * (time.perf_counter() - t0) / 3
            b, f = figures(base, path), figures(fitted, path)
            rows.append({"path": name, "action": label, "seconds": frames / model.fps, "warp": b, "latent": f, "ms": ms})
            print(f"| {name} | {label} | {frames / model.fps:.1f} | {b['slip']:.3f} / {f['slip']:.3f} | "
                  f"{b['swing_deg']:.1f} / {f['swing_deg']:.1f} | {b['mean_cm']:.1f} / {f['mean_cm']:.1f} | {ms:.0f} |",
                  flush=True)
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({"iterations": args.iterations, "rows": rows}, fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
