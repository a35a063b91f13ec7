#!/usr/bin/env python3
"""One prompt's kinematic signature at several lengths: how many samples pass, and their figures.
Short clips' actions asked for 5 s are where the everyday prompts fail, and the prior is
conditioned on the length: this shows whether a text fails at every length or only at some.

    PYTHONPATH=python /usr/bin/python3 scripts/length-probe.py "do a kick" --family kick \
        [--seconds 2,5] [--samples 9] [--model M.sinc ...]
"""
import argparse
import sys
import warnings

import sinc
from sinc import coverage


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("text")
    ap.add_argument("--family", required=True, choices=sorted(coverage.SIGNATURES))
    ap.add_argument("--seconds", default="2,5", help="comma-separated lengths")
    ap.add_argument("--samples", type=int, default=9)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--model", nargs="+", default=[None], help="one or more checkpoints (default: the shipped model)")
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    sig = coverage.SIGNATURES[args.family]
    print(f"{args.text!r}, {args.family}: {sig.what}; passes when {'>' if sig.above else '<'} {sig.threshold}")
    print("| model | seconds | passing samples | figures |")
    print("|---|---|---|---|")
    for path in args.model:
        model = sinc.load_model(path)
        for seconds in (float(s) for s in args.seconds.split(",")):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                motions = sinc.generate([args.text], seconds=seconds, samples=args.samples, seed=args.seed, model=model)
            values = [sig.measure(coverage.positions(m), m.fps) for m in motions]
            print(f"| {path or 'default'} | {seconds:g} | {sum(sig.passes(v) for v in values)}/{len(values)} | "
                  f"{', '.join(f'{v:.2f}' for v in values)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
