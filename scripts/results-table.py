#!/usr/bin/env python3
"""Markdown table rows (docs/RESULTS.md columns) from sinc-eval --json files.

    scripts/results-table.py SET "LABEL=results.json[:EVALUATOR_SUBSTRING]" ...

SET is single, pairs or unseen; the optional substring picks one evaluator's rows when the
file was written with several --evaluator flags. Files written without an evaluator give
dashes in the TEMOS and retrieval columns.
"""
import json
import sys


def rows(want, args):
    out = []
    for arg in args:
        label, spec = arg.rsplit("=", 1)  # labels may hold "=" ("p = 0.5"), paths do not
        path, _, evaluator = spec.partition(":")
        with open(path) as f:
            data = json.load(f)
        for s in data["sets"]:
            if s["set"] != want or (evaluator and evaluator not in (s.get("evaluator") or "")):
                continue
            e, q, a = s["positional"], s["retrieval"], s["animator"]

            def f(v, n=3):
                return f"{v:.{n}f}"

            cells = [label, str(s["items"]),
                     f(e["ape_root"]), f(e["ape_traj"]), f(e["ape_local"]), f(e["ape_global"]),
                     f(e["ave_root"]), f(e["ave_traj"]), f(e["ave_local"]), f(e["ave_global"]),
                     f(e["ape_part"]) if e.get("part_frames") else "-",
                     f(e["ave_part"]) if e.get("part_frames") else "-",
                     *(["-"] * 8 if q is None else  # no evaluator: no TEMOS score or retrieval
                       [f(s["temos_score"]),
                        f(100 * q["r1"], 1), f(100 * q["r2"], 1), f(100 * q["r3"], 1), f(100 * q["r5"], 1),
                        f(100 * q["r10"], 1), f(q["median_rank"], 1), str(q["candidates"])]),
                     f(a["foot_skate_speed"]), f(100 * a["foot_skate_ratio"], 1),
                     f(1000 * a["penetration_mean"], 2), f(a["jitter"], 1)]
            out.append("| " + " | ".join(cells) + " |")
    return out


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    print("\n".join(rows(sys.argv[1], sys.argv[2:])))
