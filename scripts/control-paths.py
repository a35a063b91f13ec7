#!/usr/bin/env python3
"""Paths (docs/CONTROL.md): every path of tests/data/control-paths.json walked by "walk forward",
"jog forward" and "walk forward" + "wave with the right hand", with the root-warping baseline
(sinc.generate(..., path=...), foot lock on). Per row, over the samples: the pelvis ground
track's distance from the path (mean / max, cm) and from its end (cm); thigh swing, cadence and
stance slip (sinc.gait_figures) against the same request without a path; the largest joint
acceleration (the real walks' 99.9th percentile x 1.5 = 116.9 m/s^2 is the limit); the time.

    PYTHONPATH=python /usr/bin/python3 scripts/control-paths.py [--samples 3] [--json out.json]
"""
import argparse
import json
import os
import sys
import time
import warnings

import numpy as np

import sinc

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ACTIONS = {"walk": (["walk forward"], 0.9), "jog": (["jog forward"], 1.8),
           "walk + wave": (["walk forward", "wave with the right hand"], 0.9)}  # (texts, m/s the path is timed for)
POP_LIMIT = 116.9


def max_acceleration(m) -> float:
    j = m.joints(22)
    return float((np.linalg.norm(np.diff(j, 2, axis=0), axis=-1) * m.fps ** 2).max())


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--samples", type=int, default=3)
    ap.add_argument("--model", default=None)
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    model = sinc.load_model(args.model)
    paths = json.load(open(os.path.join(ROOT, "tests", "data", "control-paths.json")))["paths"]
    rows = []
    print("| path | action | s | pelvis from path cm: mean / max | end cm | swing ° | cadence | slip (no path) "
          "| max accel m/s² | ms per sample |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for name, path in paths.items():
        length = float(np.linalg.norm(np.diff(np.asarray(path), axis=0), axis=1).sum())
        for label, (texts, speed) in ACTIONS.items():
            seconds = float(np.clip(length / speed, 2.5, 20.0))
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                t0 = time.perf_counter()
                motions = sinc.generate(texts, seconds=seconds, samples=args.samples, seed=0, model=model, path=path)
                elapsed = (time.perf_counter() - t0) / args.samples
                free = sinc.generate(texts, seconds=seconds, samples=args.samples, seed=0, model=model)
            fits = [sinc.path_fit(m, path) for m in motions]
            gait = [sinc.gait_figures(m) for m in motions]
            free_slip = float(np.nanmean([sinc.gait_figures(m)["stance_slip"] for m in free]))
            row = {"path": name, "action": label, "seconds": seconds, "path_m": length,
                   "mean_cm": 100 * float(np.mean([f["mean_m"] for f in fits])),
                   "max_cm": 100 * float(np.max([f["max_m"] for f in fits])),
                   "end_cm": 100 * float(np.max([f["end_m"] for f in fits])),
                   "swing_deg": float(np.mean([g["thigh_swing_deg"] for g in gait])),
                   "cadence": float(np.mean([g["cadence"] for g in gait])),
                   "slip": float(np.nanmean([g["stance_slip"] for g in gait])), "slip_free": free_slip,
                   "max_accel": max(max_acceleration(m) for m in motions), "ms": 1000 * elapsed,
                   "warnings": sorted({str(w.message) for w in caught if "path" in str(w.message)})}
            rows.append(row)
            print(f"| {name} | {label} | {seconds:.1f} | {row['mean_cm']:.1f} / {row['max_cm']:.1f} | {row['end_cm']:.1f} "
                  f"| {row['swing_deg']:.1f} | {row['cadence']:.2f} | {row['slip']:.3f} ({free_slip:.3f}) "
                  f"| {row['max_accel']:.0f} | {row['ms']:.0f} |", flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"samples": args.samples, "rows": rows}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
