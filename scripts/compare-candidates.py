#!/usr/bin/env python3
"""Side by side: the figures of scripts/evaluate-candidate.sh folders, first folder the baseline.

    scripts/compare-candidates.py docs/results/candidates/2026-12-21h OUT_A OUT_B ...

Prints the headline figures per folder (coverage passes, everyday prompts, circle turn, "jog
forward" curve, walk slip, trunk flips, TEMOS single / pairs / unseen, latency), then only the
coverage rows and everyday prompts whose verdict differs between folders, with the figures that
decide them (signature counts, recognition), so a candidate's gains and losses read at a glance.
"""
import argparse
import json
import os
import re
import sys


FILES = {"coverage": "coverage.json", "everyday": "everyday.json", "gait": "gait.json", "eval": "eval.json",
         "flips": "trunk-flips.json", "latency": "latency.txt"}


def load(folder: str) -> dict:
    """The folder's result files, each read once (JSON parsed, latency as text); absent ones None."""
    out = {}
    for key, name in FILES.items():
        path = os.path.join(folder, name)
        if not os.path.isfile(path):
            out[key] = None
            continue
        with open(path) as f:
            out[key] = f.read() if name.endswith(".txt") else json.load(f)
    return out


def headline(res: dict) -> dict:
    cov, day, gait, ev, flips = res["coverage"], res["everyday"], res["gait"], res["eval"], res["flips"]
    out = {}
    if cov:
        judged = [r for r in cov["rows"] if r["judged"]]
        out["coverage"] = f"{sum(r['passes'] for r in judged)}/{len(judged)}"
    if day:
        out["everyday"] = f"{day['passed']}/{len(day['rows'])}"
    if gait:
        rows = gait["rows"]
        out["circle"] = f"{rows['walk in a circle']['turn_deg']:.0f}°"
        out["jog curve"] = f"{rows['jog forward']['turn_deg']:.1f}°"
        out["walk slip"] = f"{rows['walk forward']['stance_slip']:.2f}"
    if flips:
        (entry,) = flips.values()
        out["flips"] = f"{len(entry['flipped'])}/{entry['samples']}"
    if ev:
        scores = {s["set"]: s["temos_score"] for s in ev["sets"] if s.get("method", "sinc") == "sinc"}
        out["TEMOS"] = " / ".join(f"{scores[k]:.3f}" for k in ("single", "pairs", "unseen") if k in scores)
    if res["latency"] is not None:
        # the fast path's median for one sample, text to motion (sinc-bench-inference's first row)
        m = re.search(r"text->motion\s+[0-9.]+ ms med\s+([0-9.]+) ms med", res["latency"])
        out["5 s sample"] = f"{m.group(1)} ms" if m else "?"
    return out


def verdict(passes: bool, detail: str) -> tuple:
    return passes, f"{'pass' if passes else 'FAIL'} {detail}"


def coverage_verdicts(res: dict) -> dict:
    cov = res["coverage"] or {"rows": []}
    return {r["content"]: verdict(r["passes"], f"rec {r['signature_counts']['reconstructed_kept']} "
                                  f"gen {r['signature_counts']['generated']} "
                                  f"acc {r['accuracy_generated']:.2f}/{r['accuracy_real']:.2f}")
            for r in cov["rows"] if r["judged"]}


def everyday_verdicts(res: dict) -> dict:
    day = res["everyday"] or {"rows": []}
    return {" + ".join(r["actions"]): verdict(r["passes"], " ".join(f"{fam} {v['passes']}/{len(v['values'])}"
                                                                   for fam, v in r["families"].items()))
            for r in day["rows"]}


def print_differences(title: str, per_folder: list, labels: list) -> None:
    keys = sorted({k for v in per_folder for k in v})
    differing = [k for k in keys if len({v.get(k, (None,))[0] for v in per_folder}) > 1]
    print(f"\n{title}: {len(differing)} differ")
    for k in differing:
        print(f"  {k}")
        for label, v in zip(labels, per_folder):
            print(f"    {label:28s} {v.get(k, (None, '-'))[1]}")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("folders", nargs="+", help="evaluate-candidate.sh output folders; the first is the baseline")
    args = ap.parse_args()
    missing = [f for f in args.folders if not os.path.isdir(f)]
    if missing:
        print(f"compare-candidates: not a folder: {', '.join(missing)}", file=sys.stderr)
        return 2
    labels = [os.path.basename(os.path.normpath(f)) for f in args.folders]
    results = [load(f) for f in args.folders]
    heads = [headline(r) for r in results]
    columns = list(dict.fromkeys(k for h in heads for k in h))
    print("| folder | " + " | ".join(columns) + " |")
    print("|---" * (len(columns) + 1) + "|")
    for label, h in zip(labels, heads):
        print(f"| {label} | " + " | ".join(h.get(c, "-") for c in columns) + " |")
    print_differences("coverage rows", [coverage_verdicts(r) for r in results], labels)
    print_differences("everyday prompts", [everyday_verdicts(r) for r in results], labels)
    return 0


if __name__ == "__main__":
    sys.exit(main())
