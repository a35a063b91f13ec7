#!/usr/bin/env python3
"""How well does a model's autoencoder keep each content's kinematic signature?

Passes the first 5 s of real clips through `sinc.reconstruct` and applies the content family's
signature (sinc.coverage.SIGNATURES) to the real clip and to its reconstruction. A fast probe
of the representation alone (no text, no prior): about 1 s per clip on one core.

    PYTHONPATH=python /usr/bin/python3 scripts/reconstruct-contents.py --model M.sinc \
        [--contents lieDownFloor,kickLFront1Reps] [--split train|test|both] [--max-clips 8] [--json out.json]

--speed S plays each real clip S times faster (slerped back to the model's rate) before both
signatures: a probe of whether a clip's tempo is what the autoencoder misses. --delay S holds
each clip's first pose S seconds before it (`sinc.delayed_start`, training's --delay-start): a
probe of whether the autoencoder keeps an action that comes late.
"""
import argparse
import collections
import json
import os
import sys

import numpy as np

import sinc
from sinc import coverage


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default=None, help="checkpoint (default: the shipped model)")
    ap.add_argument("--data", default=os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"),
                                                   "dataset-20fps.bin"))
    ap.add_argument("--contents", default="", help="comma-separated content labels (default: every one with a family)")
    ap.add_argument("--split", default="both", choices=["train", "test", "both"])
    ap.add_argument("--max-clips", type=int, default=8, help="clips per content and split")
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--speed", type=float, default=1.0, help="play the real clips this many times faster")
    ap.add_argument("--delay", type=float, default=0.0, help="hold each clip's first pose this many seconds first")
    ap.add_argument("--json", help="write the figures here")
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    model = sinc.load_model(args.model)
    wanted = [c for c in args.contents.split(",") if c]
    splits = ["train", "test"] if args.split == "both" else [args.split]

    by_key = collections.defaultdict(list)
    for split in splits:
        for c in sinc.dataset_clips(args.data, split=split):
            if (wanted and c["content"] in wanted) or (not wanted and c["content"] in coverage.FAMILY):
                by_key[(c["content"], split)].append(c)

    rows = []
    for (content, split), clips in sorted(by_key.items()):
        real_values, recon_values, kept = [], [], []
        for c in clips[:args.max_clips]:
            m = c["motion"]
            if args.speed != 1.0:
                m = m.copy()
                m.fps *= args.speed  # the same frames over 1 / speed of the time
            if abs(m.fps - model.fps) > 1e-6:
                m = sinc.resample(m, model.fps)
            if args.delay > 0:
                m = sinc.delayed_start(m, int(round(args.delay * model.fps)))
            m = m.slice(0, min(m.frames, int(round(args.seconds * model.fps))))
            real = coverage.signature(m, content)
            recon = coverage.signature(sinc.reconstruct(m, model), content)
            if real is None:
                break
            real_values.append(real[1])
            recon_values.append(recon[1])
            kept.append(recon[2])
        if not kept:
            continue
        row = {"content": content, "split": split, "family": coverage.FAMILY[content], "clips": len(kept),
               "kept": int(sum(kept)), "real_median": float(np.median(real_values)),
               "reconstructed_median": float(np.median(recon_values)),
               "reconstructed": [round(v, 3) for v in recon_values]}
        rows.append(row)
        print(f"{content:30s} {split:5s} {row['family']:13s} kept {row['kept']}/{row['clips']}  "
              f"real {row['real_median']:.3f}  recon {row['reconstructed_median']:.3f}  "
              f"{' '.join(f'{v:.2f}' for v in recon_values)}", flush=True)
    if args.json:
        os.makedirs(os.path.dirname(args.json) or ".", exist_ok=True)
        with open(args.json, "w") as f:
            json.dump({"model": args.model or "default", "speed": args.speed, "delay": args.delay, "rows": rows}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
