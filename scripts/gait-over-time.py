#!/usr/bin/env python3
"""Does a generated gait keep going for the whole clip? Thigh swing (and pelvis speed) of generated
motions per quarter of the clip, and the whole clip's swing / cadence / slip at several requested
lengths. A gait the training data has only in short takes steps at first and then glides.

    PYTHONPATH=python /usr/bin/python3 scripts/gait-over-time.py [--model M.sinc] [--samples 16]
        [--prompts "run forward;stroll"] [--seconds 2.5,3,4,5]
"""
import argparse
import sys

import numpy as np

import sinc

PROMPTS = ["walk forward", "run forward", "jog forward", "stroll", "walk in a circle"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default=None, help="checkpoint (default: the shipped model)")
    ap.add_argument("--samples", type=int, default=16)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--prompts", default=None, help="';'-separated (default: walk, run, jog, stroll, circle)")
    ap.add_argument("--seconds", default="2.5,3,4,5", help="requested lengths for the second table")
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    model = sinc.load_model(args.model)
    prompts = PROMPTS if not args.prompts else [p.strip() for p in args.prompts.split(";")]
    lengths = [float(s) for s in args.seconds.split(",")]
    print("5 s clips, per quarter: thigh swing ° (pelvis speed m/s), foot lock off")
    print("| prompt | 1st | 2nd | 3rd | 4th |")
    print("|---|---|---|---|---|")
    for p in prompts:
        motions = sinc.generate([p], seconds=5.0, samples=args.samples, seed=args.seed, model=model, foot_lock=False)
        rows = []
        for m in motions:
            q = m.frames // 4
            speed = np.linalg.norm(np.diff(m.joints()[:, 0, :2], axis=0), axis=1) * m.fps
            rows.append([sinc.gait_figures(m.slice(k * q, (k + 1) * q))["thigh_swing_deg"] for k in range(4)] +
                        [float(speed[k * q:(k + 1) * q].mean()) for k in range(4)])
        r = np.mean(rows, axis=0)
        print(f"| {p} | " + " | ".join(f"{r[k]:.1f} ({r[4 + k]:.2f})" for k in range(4)) + " |")
    print()
    print("whole clip at each requested length: thigh swing ° / cadence / stance slip, foot lock off")
    print("| prompt | " + " | ".join(f"{s:g} s" for s in lengths) + " |")
    print("|---" * (len(lengths) + 1) + "|")
    for p in prompts:
        cells = []
        for s in lengths:
            figs = [sinc.gait_figures(m) for m in
                    sinc.generate([p], seconds=s, samples=args.samples, seed=args.seed, model=model, foot_lock=False)]
            cells.append(" / ".join(f"{np.nanmean([f[k] for f in figs]):.2f}"
                                    for k in ("thigh_swing_deg", "cadence", "stance_slip")))
        print(f"| {p} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
