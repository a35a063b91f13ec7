#!/usr/bin/env python3
"""The everyday prompts judged over several runs of scripts/everyday.py (one per prior seed, say):
per prompt, the samples that pass every family pooled over the runs, and how many runs passed it.
A prompt whose samples pass half the time passes a 3-sample run about half the time, so one
run's count moves by 2-3 prompts with the prior's seed; the pooled rate does not.

    PYTHONPATH=python /usr/bin/python3 scripts/everyday-pooled.py --set default A/everyday.json B/everyday.json \
        --set R C/everyday.json D/everyday.json [--markdown out.md]
"""
import argparse
import json
import sys

from sinc import coverage


def pooled(paths):
    """prompt -> [samples passing every family, samples, runs passed], in the runs' prompt order."""
    table = {}
    for path in paths:
        with open(path) as f:
            rows = json.load(f)["rows"]
        for row in rows:
            name = " + ".join(row["actions"])
            verdicts = [[coverage.SIGNATURES[fam].passes(v) for v in figures["values"]]
                        for fam, figures in row["families"].items()]
            t = table.setdefault(name, [0, 0, 0])
            t[0] += sum(all(sample) for sample in zip(*verdicts))
            t[1] += len(verdicts[0])
            t[2] += bool(row["passes"])
    return table


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--set", nargs="+", action="append", required=True, metavar=("NAME", "JSON"),
                    help="a name and the everyday.json files pooled under it")
    ap.add_argument("--markdown", help="also write the table here")
    args = ap.parse_args()
    sets = []
    for s in args.set:
        if len(s) < 2:
            ap.error("--set NAME JSON [JSON ...]")
        sets.append((s[0], len(s) - 1, pooled(s[1:])))
    prompts = list(sets[0][2])
    lines = ["| prompt | " + " | ".join(f"{name} ({runs} runs): samples, runs passed" for name, runs, _ in sets) + " |",
             "|---|" + "---|" * len(sets)]
    for p in prompts:
        cells = []
        for _, _, t in sets:
            a = t.get(p)
            cells.append("-" if a is None else f"{a[0]}/{a[1]} ({a[0] / a[1]:.0%}), {a[2]}")
        lines.append(f"| {p} | " + " | ".join(cells) + " |")
    totals = []
    for name, runs, t in sets:
        s = sum(a[0] for a in t.values())
        n = sum(a[1] for a in t.values())
        passed = sum(a[2] for a in t.values())
        totals.append(f"{name}: {s}/{n} samples pass ({s / n:.0%}); {passed / runs:.1f} of {len(t)} prompts per run")
    text = "\n".join(lines) + "\n\n" + "\n".join(totals) + "\n"
    sys.stdout.write(text)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
