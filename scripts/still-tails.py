#!/usr/bin/env python3
"""How long does each content's clip stay still at its end?

A clip's still tail is its longest ending during which no joint is farther than TOL metres from
where it is on the last frame (world positions, root included, so a clip that travels has none).
Training could push a delayed start into that tail (cutting only frames that repeat the final
pose) rather than only into a crop's slack; this measures how much room that would give.

    PYTHONPATH=python /usr/bin/python3 scripts/still-tails.py [--contents bow,throwBasketball] \
        [--split train|test] [--tol 0.05,0.10]
"""
import argparse
import os

import numpy as np

import sinc


def still_tail_seconds(positions: np.ndarray, fps: float, tol: float) -> float:
    """Seconds at the end of `positions` (frames x joints x 3) within `tol` m of the last frame."""
    moved = np.abs(positions - positions[-1]).max(axis=(1, 2)) > tol
    frames = np.nonzero(moved)[0]
    still = len(moved) - 1 - frames[-1] if len(frames) else len(moved)
    return still / fps


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", default=os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"),
                                                   "dataset-20fps.bin"))
    ap.add_argument("--contents", default="kickLFront1Reps,throwBasketball,depositFloorR,grabHighR,bow,dance,"
                    "elbowToKnee1RepsLelbowStart,hopBothLegs1hops,squat1Reps,lieDownFloor,kick,punch,box,jump")
    ap.add_argument("--split", default="train", choices=["train", "test"])
    ap.add_argument("--tol", default="0.05,0.10", help="metres, comma-separated")
    args = ap.parse_args()
    tols = [float(t) for t in args.tol.split(",")]
    clips = sinc.dataset_clips(args.data, args.split, args.contents.split(","))
    rows: dict[str, list[tuple[float, list[float]]]] = {}
    for c in clips:
        m = c["motion"]
        p = sinc.forward_kinematics(m)
        rows.setdefault(c["content"], []).append((m.frames / m.fps,
                                                  [still_tail_seconds(p, m.fps, t) for t in tols]))
    print("| content | clips | median length (s) | " +
          " | ".join(f"still tail at {t:.2f} m: median (p25-p75) s" for t in tols) + " |")
    print("|---|---|---|" + "---|" * len(tols))
    for content in sorted(rows):
        lengths = np.array([r[0] for r in rows[content]])
        tails = np.array([r[1] for r in rows[content]])
        cells = " | ".join(f"{np.median(tails[:, k]):.2f} ({np.percentile(tails[:, k], 25):.2f}-"
                           f"{np.percentile(tails[:, k], 75):.2f})" for k in range(len(tols)))
        print(f"| {content} | {len(lengths)} | {np.median(lengths):.1f} | {cells} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
