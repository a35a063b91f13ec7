#!/usr/bin/env python3
"""A content's signature frame by frame, real clip against its reconstruction: where in time the
autoencoder loses it (a late bow, a brief one, a second throw).

    PYTHONPATH=python /usr/bin/python3 scripts/signature-over-time.py --contents bow [--model M.sinc] \
        [--split train|test|both] [--every 5]

Prints per clip its style, frames, the real curve and the reconstruction's, every --every frames:
the head's drop relative to the pelvis for bows, the faster wrist's speed (m/s) for throws and
punches, the mean wrist and ankle speed for dances (the per-frame forms of sinc.coverage's figures).
"""
import argparse
import os

import numpy as np

import sinc
from sinc import coverage as cv


CURVES = {"bow": cv.head_drop_curve, "fast_wrist": cv.wrist_speed_curve, "dance": cv.limb_speed_curve}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default=None, help="checkpoint (default: the shipped model)")
    ap.add_argument("--data", default=os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"),
                                                   "dataset-20fps.bin"))
    ap.add_argument("--contents", required=True, help="comma-separated content labels (bow, throw, punch or dance families)")
    ap.add_argument("--split", default="both", choices=["train", "test", "both"])
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--every", type=int, default=5, help="print every N-th frame")
    args = ap.parse_args()
    wanted = [c for c in args.contents.split(",") if c]
    for content in wanted:
        if cv.FAMILY.get(content) not in CURVES:
            ap.error(f"--contents: {content!r} is not of a family with a curve here ({', '.join(sorted(CURVES))})")
    if args.every < 1:
        ap.error("--every must be at least 1")
    sinc._native.set_num_threads(1)
    model = sinc.load_model(args.model)
    splits = ["train", "test"] if args.split == "both" else [args.split]
    for split in splits:
        for c in sinc.dataset_clips(args.data, split=split):
            if c["content"] not in wanted:
                continue
            curve = CURVES[cv.FAMILY[c["content"]]]
            real = cv.first_seconds(c["motion"], model.fps, args.seconds)
            recon = sinc.reconstruct(real, model)
            r, g = (curve(cv.positions(m), model.fps) for m in (real, recon))
            fmt = lambda v: " ".join(f"{x:5.2f}" for x in v[::args.every])  # noqa: E731
            print(f"{split:5s} {c['content']} {c['id'].rsplit('/', 1)[-1]} ({c['style'] or '-'}, {real.frames} frames)"
                  f"  peak real {np.max(r):.2f} at {int(np.argmax(r))}, recon {np.max(g):.2f} at {int(np.argmax(g))}")
            print(f"  real  {fmt(r)}")
            print(f"  recon {fmt(g)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
