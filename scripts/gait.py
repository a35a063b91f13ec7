#!/usr/bin/env python3
"""Do generated legs step? The gait benchmark of issue "Motion that steps".

Prints, for real test-split walks and runs and for generated prompts, the three gait figures
(sinc.gait_figures, defined in native/include/sinc/gait.h):
  stance slip   median (lower-ankle speed / pelvis speed) while the pelvis moves > 0.3 m/s:
                ~0 planted feet, 1 a gliding body
  cadence       switches of the lower ankle per second (2 cm hysteresis)
  thigh swing   std of the thigh's sagittal angle in the body's facing frame, degrees
plus the knees' 99th-percentile acceleration (foot lock's leg IK must not snap them), the mean
pelvis speed, travel along the frame-0 facing (negative = backwards) and the heading's turn, averaged as
|turn| (a prompt that names no side, "walk in a circle", may circle either way: a signed mean
would count a left and a right circle as no turn).
Generated rows are measured with foot lock OFF and ON (foot lock must not hide gliding legs).
A second table checks that squats still drop, and no faster than people do: the pelvis' drop
below its first-0.25-s height, its fastest descent and how far the lower ankle rises (both feet
off the floor: a hop), real test-split squats (as they are and through the model's autoencoder)
against "squat" (3 s, foot lock off and on; a
descent faster than any real squat is what made a timeline's walk -> squat boundary fail its
continuity test, docs/GAIT.md).

    PYTHONPATH=python /usr/bin/python3 scripts/gait.py [--model M.sinc] [--samples 3]
        [--seconds 5] [--json out.json] [--data build/data-cache/dataset-20fps.bin]
"""
import argparse
import json
import math
import os
import sys

import numpy as np

import sinc

PROMPTS = [
    ["walk forward"],
    ["walk in a circle"],
    ["walk backwards"],
    ["run forward"],
    ["jog forward"],
    ["stroll"],
    ["walk forward", "wave with the right hand"],
    ["walk forward", "raise both hands"],
    ["walk forward", "drink from a bottle"],
    ["run forward", "wave with the right hand"],
]
REAL_CONTENTS = {"walk": "walk (real, test split)", "run": "run (real, test split)",
                 "walk-back": "walk backwards (real, test split)"}
COLUMNS = ["thigh_swing_deg", "cadence", "stance_slip", "travel_along_facing_m", "turn_deg", "knee_accel_p99",
           "pelvis_speed"]
KNEES = [4, 5]  # SMPL left / right knee


def figures_of(motion):
    """sinc.gait_figures plus the knees' 99th-percentile acceleration (m/s^2): foot lock's IK
    must not snap the knees (real test walks 20, runs 33)."""
    f = dict(sinc.gait_figures(motion))
    p = sinc.forward_kinematics(motion)[:, KNEES]
    f["knee_accel_p99"] = float(np.percentile(np.linalg.norm(np.diff(p, 2, axis=0), axis=2) * motion.fps ** 2, 99))
    return f


def mean_of(rows):
    out = {}
    for k in COLUMNS:
        vals = [abs(r[k]) if k == "turn_deg" else r[k] for r in rows
                if not (isinstance(r[k], float) and math.isnan(r[k]))]
        out[k] = float(np.mean(vals)) if vals else float("nan")
    out["n"] = len(rows)
    return out


def real_rows(data_path, fps, limit):
    """Mean gait figures of real test-split clips per content (Bandai-Namco walks/runs)."""
    if not os.path.exists(data_path):
        print(f"gait: {data_path} not found (run `make data`): no real rows", file=sys.stderr)
        return {}
    rows = {}
    for content, name in REAL_CONTENTS.items():
        clips = sinc.dataset_clips(data_path, split="test", contents=[content])[:limit]
        figures = [figures_of(sinc.resample(c["motion"], fps)) for c in clips]
        if figures:
            rows[name] = mean_of(figures)
    return rows


def squat_figures(motion):
    z = np.asarray(motion.trans)[:, 2]
    start = z[:max(1, int(round(0.25 * motion.fps)))].mean()
    p = sinc.forward_kinematics(motion)
    lower_ankle = np.minimum(p[:, 7, 2], p[:, 8, 2])  # both feet off the floor = a hop
    return {"drop_m": float(start - z.min()), "fastest_descent_m_s": float(-(np.diff(z) * motion.fps).min()),
            "feet_lift_m": float(lower_ankle.max() - lower_ankle.min())}


def squat_rows(model, data_path, samples, seed, temperature):
    """Median squat figures (and the fastest descent's maximum) of real and generated squats."""
    def summary(figures):
        return {"drop_m": float(np.median([f["drop_m"] for f in figures])),
                "fastest_descent_m_s": float(np.median([f["fastest_descent_m_s"] for f in figures])),
                "fastest_descent_max_m_s": float(np.max([f["fastest_descent_m_s"] for f in figures])),
                "feet_lift_m": float(np.median([f["feet_lift_m"] for f in figures])),
                "n": len(figures)}
    rows = {}
    if os.path.exists(data_path):
        clips = sinc.dataset_clips(data_path, split="test", contents=["squat1Reps"])
        if clips:
            real = [sinc.resample(c["motion"], model.fps) for c in clips]
            rows["squat (real, test split)"] = summary([squat_figures(m) for m in real])
            # What the autoencoder can represent of them: a squat that already falls or lifts its
            # feet here is the VAE's fault, not the prior's.
            rows["squat (real, reconstructed)"] = summary([squat_figures(sinc.reconstruct(m, model)) for m in real])
    for lock in (False, True):
        motions = sinc.generate("squat", seconds=3.0, samples=max(samples, 8), seed=seed, model=model,
                                foot_lock=lock, temperature=temperature)
        rows["squat" + (" [foot lock]" if lock else "")] = summary([squat_figures(m) for m in motions])
    return rows


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default=None, help="checkpoint (default: the shipped model)")
    ap.add_argument("--samples", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--temperature", type=float, default=None,
                    help="sampling noise scale (default: the model's sample_temperature; 0 = latent mean)")
    ap.add_argument("--prompts", default=None, help="only these prompts (';'-separated, '+' joins simultaneous actions)")
    ap.add_argument("--real-limit", type=int, default=14)
    ap.add_argument("--data", default=os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"),
                                                   "dataset-20fps.bin"))
    ap.add_argument("--guidance", type=float, default=None,
                    help="the latent prior's classifier-free guidance (default: the model's own)")
    ap.add_argument("--prior-steps", type=int, default=None, help="DDIM steps (default: the model's own)")
    ap.add_argument("--no-locked", action="store_true", help="measure with foot lock off only")
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    model = sinc.load_model(args.model)
    if args.guidance is not None or args.prior_steps is not None:
        config = model.config
        model.set_prior_sampling(args.prior_steps or config["prior_sample_steps"],
                                 args.guidance if args.guidance is not None else config["prior_guidance"])
    results = real_rows(args.data, model.fps, args.real_limit)
    prompts = PROMPTS if not args.prompts else [[a.strip() for a in p.split("+")] for p in args.prompts.split(";")]
    for actions in prompts:
        for lock in (False,) if args.no_locked else (False, True):
            motions = sinc.generate(actions, seconds=args.seconds, samples=args.samples, seed=args.seed,
                                    model=model, foot_lock=lock, temperature=args.temperature)
            name = " + ".join(actions) + (" [foot lock]" if lock else "")
            results[name] = mean_of([figures_of(m) for m in motions])
    print("| motion | thigh swing ° | cadence steps/s | stance slip | along facing m | abs turn ° | knee accel p99 m/s² "
          "| pelvis m/s |")
    print("|---|---|---|---|---|---|---|---|")
    for name, r in results.items():
        print(f"| {name} | " + " | ".join(f"{r[c]:.2f}" for c in COLUMNS) + " |")
    squats = squat_rows(model, args.data, args.samples, args.seed, args.temperature)
    print("\n| squat | pelvis drop m (median) | fastest descent m/s (median / max) | lower ankle's rise m (median) | n |")
    print("|---|---|---|---|---|")
    for name, r in squats.items():
        print(f"| {name} | {r['drop_m']:.2f} | {r['fastest_descent_m_s']:.2f} / {r['fastest_descent_max_m_s']:.2f} "
              f"| {r['feet_lift_m']:.2f} | {r['n']} |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"model": args.model or "default", "samples": args.samples, "seconds": args.seconds,
                       "seed": args.seed, "temperature": args.temperature, "guidance": args.guidance,
                       "prior_steps": args.prior_steps, "rows": results, "squats": squats}, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
