#!/usr/bin/env python3
"""Waypoints (docs/CONTROL.md): three waypoints over 6 s (0, 0) -> (2, 1) at 3 s -> (4, 0) at 6 s
for "walk forward", "jog forward" and walk + wave, 3 samples each (seed 0, the shipped default,
one thread): the pelvis joint's ground distance from each waypoint at its frame (the issue asks
<= 10 cm).

    PYTHONPATH=python /usr/bin/python3 scripts/control-waypoints.py [--model M] [--samples 3]
"""
import argparse
import sys

import numpy as np

import sinc

WAYPOINTS = [{"time": 0.0, "position": [0, 0]}, {"time": 3.0, "position": [2, 1]}, {"time": 6.0, "position": [4, 0]}]
ACTIONS = [["walk forward"], ["jog forward"], ["walk forward", "wave with the right hand"]]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default=None)
    ap.add_argument("--samples", type=int, default=3)
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    model = sinc.load_model(args.model)
    print("| action | " + " | ".join(f"at {w['time']:g} s, cm (max)" for w in WAYPOINTS) + " |")
    print("|---|" + "---|" * len(WAYPOINTS))
    for actions in ACTIONS:
        motions = sinc.generate(actions, seconds=6.0, samples=args.samples, seed=0, model=model, waypoints=WAYPOINTS)
        pelvis = [(m.joints(22)[:, 0, :2], m.fps) for m in motions]
        cells = []
        for w in WAYPOINTS:
            errors = [np.linalg.norm(p[min(int(round(w["time"] * fps)), len(p) - 1)] - np.asarray(w["position"], float))
                      for p, fps in pelvis]
            cells.append(f"{100 * max(errors):.1f}")
        print(f"| {' + '.join(actions)} | " + " | ".join(cells) + " |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
