#!/usr/bin/env python3
"""One kinematic signature (sinc.coverage.SIGNATURES) on the real clips of every content: how its
figure spreads and how often it passes, per content and split. How a family's threshold is
checked against its own clips and against every other content's.

    PYTHONPATH=python /usr/bin/python3 scripts/signature-on-real.py floor_reach \
        [--datasets hdm05,cmuextra,bandai1,quaternius,deepmimic]
"""
import argparse
import collections
import os

import numpy as np

import sinc
from sinc import coverage


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("family", choices=sorted(coverage.SIGNATURES))
    ap.add_argument("--data", default=os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"),
                                                   "dataset-20fps.bin"))
    ap.add_argument("--datasets", default="hdm05,cmuextra,bandai1,quaternius,deepmimic",
                    help="comma-separated (bandai2 and reactidle are large and hold only walks, hand actions and idling)")
    args = ap.parse_args()
    sig = coverage.SIGNATURES[args.family]
    wanted = set(args.datasets.split(","))
    figures = collections.defaultdict(list)
    for split in ("train", "test"):
        for c in sinc.dataset_clips(args.data, split):
            if c["dataset"] in wanted:
                m = c["motion"]
                figures[(c["content"], split)].append(sig.measure(coverage.positions(m), m.fps))
    print(f"{sig.family}: {sig.what}; passes when {'>' if sig.above else '<'} {sig.threshold}")
    print("| content | its family | split | clips | min | median | max | pass |")
    print("|---|---|---|---|---|---|---|---|")
    for (content, split), v in sorted(figures.items()):
        v = np.array(v)
        passing = sum(sig.passes(x) for x in v)
        print(f"| {content} | {coverage.FAMILY.get(content, '-')} | {split} | {len(v)} | {v.min():.2f} | "
              f"{np.median(v):.2f} | {v.max():.2f} | {passing}/{len(v)} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
