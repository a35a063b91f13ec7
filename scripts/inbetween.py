#!/usr/bin/env python3
"""In-betweening on held-out real takes (docs/CONTROL.md): the middle GAP seconds of each test-split
take are dropped and made again from the poses at both ends, by
- latent: sinc.generate(take's own text, keys=both ends, "world": the pelvis too), seed 0, foot
  lock on: the sample's latent fitted to both keys through the decoder (sinc/latent_fit.h),
  placed on the first key, then both held exactly (sinc.hold_key_poses);
- blend: the same text generated without keys, laid from the first key's pelvis to the last's
  (sinc.follow_waypoints), then both keys held (key_method "blend");
- slerp: every joint rotation slerped and the pelvis moved linearly from the first key to the last.
Against the real frames: mean joint position error (m, world) and foot skating (mean horizontal
speed of the ankles and feet on the frames they are within 5 cm of the take's floor, m/s; each
motion judged by its own feet).

    PYTHONPATH=python /usr/bin/python3 scripts/inbetween.py [--gap 1.5] [--takes 8] [--contents walk,run,...] [--json out.json]
"""
import argparse
import json
import os
import sys
import time
import warnings

import numpy as np

import sinc

FEET = [7, 8, 10, 11]


def slerp_gap(motion, a, b):
    """Frames a..b of motion made by slerping the rotations and lerping the root from a to b."""
    out = motion.slice(a, b + 1)
    q = np.asarray(out.poses).reshape(out.frames, -1, 3)
    ra, rb = [sinc.axis_angle_to_quat(q[0, j]) for j in range(q.shape[1])], [sinc.axis_angle_to_quat(q[-1, j]) for j in range(q.shape[1])]
    trans = np.asarray(out.trans)
    for k in range(1, out.frames - 1):
        w = k / (out.frames - 1)
        for j in range(q.shape[1]):
            qa, qb = np.array(ra[j]), np.array(rb[j])
            if np.dot(qa, qb) < 0:
                qb = -qb
            theta = np.arccos(np.clip(np.dot(qa, qb), -1, 1))
            qs = qa if theta < 1e-6 else (np.sin((1 - w) * theta) * qa + np.sin(w * theta) * qb) / np.sin(theta)
            q[k, j] = sinc.quat_to_axis_angle(qs / np.linalg.norm(qs))
        trans[k] = (1 - w) * trans[0] + w * trans[-1]
    out.poses = q.reshape(out.frames, -1)
    out.trans = trans
    return out


def skate(joints, fps, floor):
    """Mean horizontal speed of the ankle and foot joints on the frames they are within 5 cm of
    the floor (each motion judged by its own feet, as foot-skating ratios are)."""
    speed = np.linalg.norm(np.diff(joints[:, FEET, :2], axis=0), axis=-1) * fps   # (T-1, 4)
    low = joints[:, FEET, 2] < floor + 0.05
    planted = low[1:] & low[:-1]
    return float(speed[planted].mean()) if planted.any() else float("nan")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--gap", type=float, default=1.5)
    ap.add_argument("--takes", type=int, default=8)
    ap.add_argument("--contents", default="walk,run,walk-back,squat1Reps,wave-right-hand,jogLeftCircle4StepsRstart")
    ap.add_argument("--data", default=os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"), "dataset-20fps.bin"))
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    model = sinc.load_model()
    print(f"| content | takes | joint error m: latent / blend / slerp | foot skating m/s: latent / blend / slerp / real "
          "| ms per take (latent) |")
    print("|---|---|---|---|---|")
    results = []
    for content in args.contents.split(","):
        clips = [c for c in sinc.dataset_clips(args.data, split="test", contents=[content])
                 if c["motion"].frames >= int((args.gap + 2.0) * model.fps)][:args.takes]
        rows = []
        for c in clips:
            m = sinc.resample(c["motion"], model.fps)
            n = int(round(args.gap * model.fps))
            a = (m.frames - n) // 2
            b = a + n
            real = m.slice(a, b + 1)
            J = m.joints(22)
            keys = [{"time": 0.0, "joints": J[a].tolist(), "world": True},
                    {"time": n / model.fps, "joints": J[b].tolist(), "world": True}]
            seconds = (n + 1) / model.fps
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                t0 = time.perf_counter()
                latent = sinc.generate([c["texts"][0]], seconds=seconds, model=model, seed=0, keys=keys)[0]
                elapsed = time.perf_counter() - t0
                gen = sinc.generate([c["texts"][0]], seconds=seconds, model=model, seed=0)[0]
            ends = [{"time": 0.0, "position": J[a, 0, :2].tolist()},
                    {"time": n / model.fps, "position": J[b, 0, :2].tolist()}]
            if np.linalg.norm(J[b, 0, :2] - J[a, 0, :2]) < 0.02:  # a take that stays: one place
                ends = ends[:1]
            gen = sinc.follow_waypoints(gen, ends)
            blend = sinc.hold_key_poses(gen, keys)
            lerp = slerp_gap(m, a, b)
            rj = real.joints(22)
            floor = float(J[:, FEET, 2].min())
            err = lambda x: float(np.linalg.norm(x.joints(22)[1:-1] - rj[1:-1], axis=-1).mean())
            sk = lambda x: skate(x.joints(22), model.fps, floor)
            rows.append((err(latent), err(blend), err(lerp), sk(latent), sk(blend), sk(lerp), skate(rj, model.fps, floor),
                         1000 * elapsed))
        if not rows:
            continue
        r = np.nanmean(np.array(rows), axis=0)
        print(f"| {content} | {len(rows)} | {r[0]:.3f} / {r[1]:.3f} / {r[2]:.3f} | {r[3]:.3f} / {r[4]:.3f} / {r[5]:.3f} / "
              f"{r[6]:.3f} | {r[7]:.0f} |", flush=True)
        results.append({"content": content, "takes": len(rows), "error_latent": r[0], "error_blend": r[1],
                        "error_slerp": r[2], "skate_latent": r[3], "skate_blend": r[4], "skate_slerp": r[5],
                        "skate_real": r[6], "ms_latent": r[7]})
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"gap_s": args.gap, "rows": results}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
