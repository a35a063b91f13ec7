#!/usr/bin/env python3
"""Everyday prompts (sinc.everyday.PROMPTS) through a model: each prompt's signature figures
over its samples and whether it passes; then the prompts outside the data and their warnings.

    PYTHONPATH=python /usr/bin/python3 scripts/everyday.py [--model M.sinc] [--samples 3] [--json out.json]
"""
import argparse
import json
import sys

import sinc
from sinc import everyday


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default=None)
    ap.add_argument("--samples", type=int, default=3)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json")
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    model = sinc.load_model(args.model)
    rows = everyday.run(args.samples, args.seed, model)
    print("| prompt | family: passing samples (figures) | pass |")
    print("|---|---|---|")
    for r in rows:
        cells = "; ".join(f"{f}: {v['passes']}/{args.samples} ({', '.join(f'{x:.2f}' for x in v['values'])})"
                          for f, v in r["families"].items())
        print(f"| {' + '.join(r['actions'])} | {cells} | {'yes' if r['passes'] else 'no'} |")
    passed = sum(r["passes"] for r in rows)
    print(f"\n{passed} of {len(rows)} prompts pass ({100.0 * passed / len(rows):.0f} %).")
    outside = everyday.outside_warnings(model)
    for text, words in outside.items():
        print(f"- outside the data: {text!r}: {'warned: ' + ', '.join(words) if words else 'NO WARNING'}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"model": args.model or "default", "samples": args.samples, "rows": rows,
                       "passed": passed, "outside": outside}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
