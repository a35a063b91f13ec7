#!/usr/bin/env python3
"""Does a model's decoder ever flip the body in one frame? Generates 8 samples x 2 seeds of each
prompt below (5 s, foot lock off) and lists the samples where the trunk (pelvis -> spine3) turns
more than 90 degrees between two frames: a one-frame upside-down pose that no real motion has and
that foot lock does not hide. The shipped 2026-12-21e default flips in none of these 368 samples
and in 2 of 1,104 with seeds 2-7 (docs/results/candidates/2026-12-21h-jog/trunk-flips*).

    PYTHONPATH=python /usr/bin/python3 scripts/trunk-flips.py --model M.sinc [--model M2.sinc] [--json OUT]
"""
import argparse
import json
import sys
import warnings

import numpy as np

import sinc

PROMPTS = ["walk in a circle", "walk forward", "run forward", "jog forward", "walk backwards", "jog in a circle",
           "stand still", "wave with the right hand", "sit down", "lie down on the floor", "jump", "kick", "bow",
           "dance", "throw a ball", "walk to the left", "turn around", "squat", "crawl on all fours",
           "walk and turn left", "walk and turn right", "do a kick", "kick with the left foot"]
SPINE3 = sinc.JOINT_NAMES.index("spine3")


def trunk_flip_frames(motion) -> list[int]:
    """Frames t where the trunk's direction at t+1 is more than 90 degrees from its direction at t."""
    j = motion.joints(22)
    up = j[:, SPINE3] - j[:, 0]
    up /= np.linalg.norm(up, axis=1, keepdims=True)
    return [int(t) for t in np.where((up[1:] * up[:-1]).sum(1) < 0.0)[0]]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", action="append", help="checkpoint (repeatable; default: the shipped model)")
    ap.add_argument("--json", help="write the flipped samples here")
    args = ap.parse_args()
    warnings.simplefilter("ignore", sinc.SincWarning)
    sinc._native.set_num_threads(1)
    report = {}
    for path in args.model or [None]:
        model = sinc.load_model(path)
        flipped, n = [], 0
        for text in PROMPTS:
            for seed in (0, 1):
                for i, m in enumerate(sinc.generate([text], seconds=5, samples=8, seed=seed, model=model, foot_lock=False)):
                    n += 1
                    frames = trunk_flip_frames(m)
                    if frames:
                        flipped.append({"text": text, "seed": seed, "sample": i, "frame": frames[0]})
        report[path or "default"] = {"samples": n, "flipped": flipped}
        where = " ".join(f"{f['text']}#{f['seed']}.{f['sample']}@{f['frame']}" for f in flipped)
        print(f"{path or 'default'}: {len(flipped)} of {n} samples flip the trunk in one frame  {where}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
