#!/usr/bin/env python3
"""Cost of a timeline: a 20 s, 4-track shot generated with the shipped model on one thread.

    PYTHONPATH=python /usr/bin/python3 scripts/bench-timeline.py [--repeats 10] [--model M.sinc]

Prints the median and best wall time of sinc.generate_timeline (model already loaded), the
generator windows it needed and the per-window cost, then the same shot with foot lock off.
"""
import argparse
import statistics
import sys
import time

import sinc

SHOT = [
    {"text": "walk forward", "start": 0, "end": 12, "track": 0},
    {"text": "run forward", "start": 12, "end": 20, "track": 0},
    {"text": "wave with the right hand", "start": 2, "end": 6, "track": 1},
    {"text": "raise both hands", "start": 14, "end": 17, "track": 1},
    {"text": "look to the left", "start": 7, "end": 9, "track": 2},
    {"text": "drink from a bottle", "start": 9, "end": 12, "track": 3},
]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeats", type=int, default=10)
    ap.add_argument("--model", default=None)
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    model = sinc.load_model(args.model)
    for lock in (True, False):
        sinc.generate_timeline(SHOT, model=model, foot_lock=lock)  # warm-up (decoder caches per length)
        times = []
        for r in range(args.repeats):
            t0 = time.perf_counter()
            m = sinc.generate_timeline(SHOT, seed=r, model=model, foot_lock=lock)[0]
            times.append(time.perf_counter() - t0)
        windows = sinc._native.generate_timeline(model, sinc.timeline.normalize_entries(SHOT), 0.0, 1, 0, False,
                                                 lock, -1.0)[0]["windows"]
        print(f"20 s, 4 tracks, {len(SHOT)} entries, foot lock {'on' if lock else 'off'}: median "
              f"{1000 * statistics.median(times):.1f} ms, best {1000 * min(times):.1f} ms over {args.repeats} "
              f"({windows} generator windows, {m.frames} frames at {m.fps:g} fps)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
