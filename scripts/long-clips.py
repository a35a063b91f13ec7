#!/usr/bin/env python3
"""Clips longer than the model's 5 s training crops: do the legs keep stepping, and the arm action
keep going, for the whole clip? Per 2.5 s window of `sinc.generate(..., seconds=S)` (foot lock off,
so the model's own legs are measured; --foot-lock: on, as users get it): cadence (steps/s), thigh swing (degrees), stance slip, and
for prompts with an arm action the share of frames with the named wrist above its shoulder; plus
the clip's largest joint acceleration against the real walks' 99.9th percentile (seams must not
pop) and whether the samples differ. Columns: per window "steps/s / swing / slip [/ hand up]", then
the largest joint acceleration within 0.5 s of a window seam (elsewhere in brackets, m/s^2).

    PYTHONPATH=python /usr/bin/python3 scripts/long-clips.py [--model M.sinc] [--seconds 10,20]
        [--samples 2] [--foot-lock] [--json out.json]
"""
import argparse
import json
import os
import sys

import numpy as np

import sinc
from sinc import coverage

PROMPTS = [["walk forward"], ["walk in a circle"], ["run forward"], ["walk forward", "wave with the right hand"]]
WINDOW_SECONDS = 2.5


def joint_acceleration(m) -> np.ndarray:
    """Per frame, the largest joint acceleration (m/s^2) of the 22 joints."""
    p = np.asarray(m.joints(), dtype=np.float64)
    a = np.diff(p, n=2, axis=0) * m.fps * m.fps
    return np.linalg.norm(a, axis=2).max(axis=1)


def real_acceleration_p999(data: str, fps: float) -> float:
    accs = []
    for c in sinc.dataset_clips(data, split="test", contents=["walk"])[:20]:
        m = c["motion"] if abs(c["motion"].fps - fps) < 1e-6 else sinc.resample(c["motion"], fps)
        accs.append(joint_acceleration(m))
    return float(np.percentile(np.concatenate(accs), 99.9))


def seam_frames(frames: int, fps: float) -> list[int]:
    """Where a long clip's 5 s windows hand over (mirrors windows_of and the owners' midpoints in
    native/src/compose/timeline.cpp: windows of 5 s stepping by 4 s, the last one ending at the end)."""
    W, O = int(round(5.0 * fps)), int(round(1.0 * fps))
    if frames <= W:
        return []
    wins, a = [], 0
    while True:
        if a + W >= frames:
            wins.append((max(0, frames - W), frames))
            break
        wins.append((a, a + W))
        a += W - O
    return [(wins[k][1] + wins[k + 1][0]) // 2 for k in range(len(wins) - 1)]


def windows(m):
    n = int(round(WINDOW_SECONDS * m.fps))
    return [m.slice(k, min(m.frames, k + n)) for k in range(0, m.frames - n + 1, n)]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default=None)
    ap.add_argument("--data", default=os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"),
                                                   "dataset-20fps.bin"))
    ap.add_argument("--seconds", default="10,20")
    ap.add_argument("--samples", type=int, default=8)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--foot-lock", action="store_true", help="measure with foot lock on (pops at its pin hand-overs)")
    ap.add_argument("--json")
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    model = sinc.load_model(args.model)
    real_p999 = real_acceleration_p999(args.data, model.fps)
    print(f"real walks (test split): joint acceleration p99.9 {real_p999:.1f} m/s^2; limit 1.5x = {1.5 * real_p999:.1f}")
    rows = []
    for seconds in [float(s) for s in args.seconds.split(",")]:
        for actions in PROMPTS:
            motions = sinc.generate(actions, seconds=seconds, samples=args.samples, seed=args.seed, model=model,
                                    foot_lock=args.foot_lock)
            arm = len(actions) > 1
            per_window = []
            for w in range(len(windows(motions[0]))):
                figures = [sinc.gait_figures(windows(m)[w]) for m in motions]
                cell = {"cadence": float(np.mean([f["cadence"] for f in figures])),
                        "swing": float(np.mean([f["thigh_swing_deg"] for f in figures])),
                        "slip": float(np.nanmean([f["stance_slip"] for f in figures]))}
                if arm:
                    cell["hand_up"] = float(np.mean([coverage.right_hand_up(coverage.positions(windows(m)[w]),
                                                                            model.fps) for m in motions]))
                per_window.append(cell)
            # Joint acceleration within 0.5 s of each window seam, and anywhere else.
            seams = seam_frames(motions[0].frames, model.fps)
            near = np.zeros(motions[0].frames - 2, dtype=bool)
            for b in seams:
                near[max(0, b - 1 - int(0.5 * model.fps)):b - 1 + int(0.5 * model.fps)] = True
            acc = [joint_acceleration(m) for m in motions]
            peak = float(max(a[near].max() if near.any() else 0.0 for a in acc))
            elsewhere = float(max(a[~near].max() for a in acc))
            differ = bool(len(motions) < 2 or np.abs(np.asarray(motions[0].poses) - np.asarray(motions[1].poses)).max() > 1e-3)
            row = {"actions": actions, "seconds": seconds, "windows": per_window, "seam_peak_acceleration": peak,
                   "peak_acceleration_elsewhere": elsewhere, "seams_s": [b / model.fps for b in seams],
                   "samples_differ": differ}
            rows.append(row)
            cells = " | ".join(f"{c['cadence']:.2f} / {c['swing']:.1f}° / {c['slip']:.2f}" +
                               (f" / {c['hand_up']:.2f}" if arm else "") for c in per_window)
            print(f"| {' + '.join(actions)} | {seconds:g} s | {cells} | {peak:.1f} ({elsewhere:.1f}) | "
                  f"{'yes' if differ else 'NO'} |", flush=True)
    if args.json:
        os.makedirs(os.path.dirname(args.json) or ".", exist_ok=True)
        with open(args.json, "w") as f:
            json.dump({"model": args.model or "default", "foot_lock": args.foot_lock, "real_acceleration_p999": real_p999, "rows": rows}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
