#!/usr/bin/env python3
"""Continuity of a timeline at its boundaries against real mocap (issue "Timeline").

Generates the shot of tests/python/test_timeline.py (walk 0-6 s, wave with the right hand 2-4 s,
squat 6-8 s), measures joint speed and acceleration (all 22 joints, 20 fps) in +-6 frames around
each boundary, and compares them with the same figures of real mocap at the model's frame rate:
the test split's real walks (Bandai-Namco, what the shot's legs do) and the whole test split
(every dataset and action). Prints a table and writes JSON.

    PYTHONPATH=python /usr/bin/python3 scripts/timeline-continuity.py \\
        [--json docs/results/timeline/continuity.json] [--seeds 0,1,2]
"""
import argparse
import json
import os
import sys

import numpy as np

import sinc

SHOT = [{"text": "walk forward", "start": 0, "end": 6},
        {"text": "wave with the right hand", "start": 2, "end": 4, "track": 1},
        {"text": "squat", "start": 6, "end": 8}]
BOUNDARIES = (2, 4, 6)
HALF_WINDOW = 6  # frames: the cross-fade and a margin


def speed_accel(motion):
    p = sinc.forward_kinematics(motion)
    v = np.linalg.norm(np.diff(p, axis=0), axis=2) * motion.fps
    a = np.linalg.norm(np.diff(p, 2, axis=0), axis=2) * motion.fps ** 2
    return v, a


def real_percentiles(clips, fps):
    vs, accs = [], []
    for c in clips:
        m = sinc.resample(c["motion"], fps)
        if m.frames < 3:
            continue
        v, a = speed_accel(m)
        vs.append(v.ravel())
        accs.append(a.ravel())
    v, a = np.concatenate(vs), np.concatenate(accs)
    return {"clips": len(vs), "speed_p95": float(np.percentile(v, 95)), "speed_p99": float(np.percentile(v, 99)),
            "accel_p95": float(np.percentile(a, 95)),
            "accel_p99": float(np.percentile(a, 99))}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", default=None)
    ap.add_argument("--seeds", default="0,1,2")
    ap.add_argument("--data", default=os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"),
                                                   "dataset-20fps.bin"))
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    model = sinc.load_model()
    fps = model.fps
    test = sinc.dataset_clips(args.data, split="test")
    real = {"real walks (test split)": real_percentiles([c for c in test if c["content"] == "walk"], fps),
            "all real clips (test split)": real_percentiles(test, fps)}
    shots = []
    for seed in [int(s) for s in args.seeds.split(",")]:
        shot = sinc.generate_timeline(SHOT, seed=seed, model=model)[0]
        v, a = speed_accel(shot)
        away_a = np.ones(len(a), bool)
        away_v = np.ones(len(v), bool)
        rows = {}
        for b in BOUNDARIES:
            w = slice(int(b * fps) - HALF_WINDOW, int(b * fps) + HALF_WINDOW)
            away_a[w] = False
            away_v[w] = False
            rows[f"{b} s"] = {"speed_max": float(v[w].max()), "speed_p95": float(np.percentile(v[w], 95)),
                              "accel_p95": float(np.percentile(a[w], 95)),
                              "accel_max": float(a[w].max())}
        rows["away from boundaries"] = {"speed_max": float(v[away_v].max()),
                                        "speed_p95": float(np.percentile(v[away_v], 95)),
                                        "accel_p95": float(np.percentile(a[away_a], 95)),
                                        "accel_p99": float(np.percentile(a[away_a], 99))}
        shots.append({"seed": seed, "rows": rows})
    print("| reference | clips | speed p95 / p99 m/s | accel p95 / p99 m/s² |")
    print("|---|---|---|---|")
    for name, r in real.items():
        print(f"| {name} | {r['clips']} | {r['speed_p95']:.2f} / {r['speed_p99']:.2f} | {r['accel_p95']:.1f} / {r['accel_p99']:.1f} |")
    print()
    print("| seed | window | speed p95 / max m/s | accel p95 m/s² | accel max (p99 away) m/s² |")
    print("|---|---|---|---|---|")
    for s in shots:
        for name, r in s["rows"].items():
            top = r.get("accel_max", r.get("accel_p99"))
            print(f"| {s['seed']} | {name} | {r['speed_p95']:.2f} / {r['speed_max']:.2f} | {r['accel_p95']:.1f} | {top:.1f} |")
    if args.json:
        os.makedirs(os.path.dirname(args.json) or ".", exist_ok=True)
        with open(args.json, "w") as f:
            json.dump({"shot": SHOT, "half_window_frames": HALF_WINDOW, "fps": fps, "real": real, "shots": shots},
                      f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
