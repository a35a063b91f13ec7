#!/usr/bin/env python3
"""What constraints cost (docs/CONTROL.md): the median time of sinc.generate on one thread for
10 s of "walk forward" plain, with a path, with a path and two targets, through three
waypoints, and for 3 s clips with two key poses (fitted by the latent, or only blended).

    PYTHONPATH=python /usr/bin/python3 scripts/control-timing.py [--runs 8]
"""
import argparse
import statistics
import sys
import time
import warnings

import sinc

PATH = [[0, 0], [4, 0], [4, 4]]
TARGETS = [{"joint": "right_wrist", "start": 1.0, "end": 2.0, "position": [1.0, -0.3, 1.2]},
           {"joint": "left_wrist", "start": 6.0, "end": 7.0, "position": [4.3, 1.5, 1.2]}]
WAYPOINTS = [{"time": 0, "position": [0, 0]}, {"time": 5, "position": [4, 1]}, {"time": 10, "position": [8, 0]}]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", type=int, default=8)
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    warnings.simplefilter("ignore")
    model = sinc.load_model()
    pose = sinc.generate(["do a squat"], seconds=3.0, model=model)[0].joints(22)
    keys = [{"time": 0.5, "joints": pose[10].tolist()}, {"time": 2.5, "joints": pose[50].tolist()}]
    cases = {
        "10 s plain": dict(actions=["walk forward"], seconds=10.0),
        "10 s with a path": dict(actions=["walk forward"], seconds=10.0, path=PATH),
        "10 s with a path and two targets": dict(actions=["walk forward"], seconds=10.0, path=PATH, targets=TARGETS),
        "10 s through three waypoints": dict(actions=["walk forward"], seconds=10.0, waypoints=WAYPOINTS),
        "3 s plain": dict(actions=["walk forward"], seconds=3.0),
        "3 s with two key poses, latent fit": dict(actions=["walk forward"], seconds=3.0, keys=keys),
        "3 s with two key poses, blended": dict(actions=["walk forward"], seconds=3.0, keys=keys, key_method="blend"),
    }
    print("| request | ms (median of %d, one thread) |" % args.runs)
    print("|---|---|")
    for name, kw in cases.items():
        times = []
        for _ in range(args.runs):
            t0 = time.perf_counter()
            sinc.generate(model=model, **kw)
            times.append(1000 * (time.perf_counter() - t0))
        print(f"| {name} | {statistics.median(times):.0f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
