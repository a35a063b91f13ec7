#!/usr/bin/env python3
"""Coverage: which of the data's actions does the model make? One row per content label.

For every content: its clips and minutes; the action recogniser (sinc.coverage.Recognizer,
trained here on the real train clips' first 5 s) on real test clips (the ceiling), on their
reconstructions through the model's autoencoder, and on motions generated from the content's
own text; the content family's kinematic signature (sinc.coverage.SIGNATURES) on the same three.
A content passes when it is generated with recognition accuracy >= 0.7 x the real test accuracy
(measured on 12 samples) and its signature in >= 2 of 3 samples, and its reconstructions keep the signature on >= 80 % of
the test clips that show it (a real clip without the signature has none to keep; the rate over
all test clips is reported beside it). Contents under 8 train clips are reported but not judged.
Recognition counts a sample named as any content generated from the same sentence ("dance" is
both Bandai's short dances and the other datasets' dances); --own-label-only counts its own label.

    PYTHONPATH=python /usr/bin/python3 scripts/coverage.py [--model M.sinc] [--samples 3] \
        [--label NAME --update docs/COVERAGE.md] [--json docs/results/coverage/NAME.json]
"""
import argparse
import collections
import json
import os
import sys

import numpy as np

import sinc
from sinc import coverage

MIN_JUDGED_CLIPS = 8


def generated_seconds(real_clips, args):
    """--length real: the content's real clips' median length (1 s to --seconds); fixed: --seconds."""
    if args.length == "fixed":
        return args.seconds
    return coverage.generation_seconds([m.seconds for m in real_clips], longest=args.seconds)


def rate(flags):
    return (sum(flags) / len(flags)) if flags else None


def fmt_rate(flags):
    return "-" if not flags else f"{sum(flags)}/{len(flags)}"


def fmt_acc(x):
    return "-" if x is None else f"{x:.2f}"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default=None, help="checkpoint (default: the shipped model)")
    ap.add_argument("--data", default=os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"),
                                                   "dataset-20fps.bin"))
    ap.add_argument("--samples", type=int, default=3, help="generated samples per content (the signature's)")
    ap.add_argument("--recognition-samples", type=int, default=12,
                    help="generated samples the recogniser's accuracy is measured on (the first --samples of them "
                         "are the signature's): 3 samples can only read 0, 0.33, 0.67 or 1")
    ap.add_argument("--seconds", type=float, default=5.0, help="real clips are read for their first S seconds")
    ap.add_argument("--length", choices=("real", "fixed"), default="real",
                    help="real: each content is generated as long as its real train clips (median, 1 s to "
                         "--seconds), as the recogniser saw them (ACTOR's protocol); fixed: every content --seconds")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--no-foot-lock", action="store_true", help="generate without foot lock")
    ap.add_argument("--markdown", help="write the table here")
    ap.add_argument("--update", help="replace the table between the coverage markers of this file (docs/COVERAGE.md)")
    ap.add_argument("--label", default=None, help="the model's name in the table (default: its path)")
    ap.add_argument("--json", help="write every figure here")
    ap.add_argument("--own-label-only", action="store_true",
                    help="recognition counts only the content's own label (the reading before 2026-12-25), not "
                         "the contents generated from the same sentence")
    ap.add_argument("--contents", help="comma-separated content labels: only their rows (a quick look while "
                                       "training; the recogniser still learns every content)")
    args = ap.parse_args()
    only = set(args.contents.split(",")) if args.contents else None
    if only and args.update:
        ap.error("--contents makes a partial table: it cannot --update the document's")
    sinc._native.set_num_threads(1)
    model = sinc.load_model(args.model)
    fps = model.fps

    clips = {split: sinc.dataset_clips(args.data, split=split) for split in ("train", "test")}
    by_content = collections.defaultdict(lambda: {"train": [], "test": []})
    for split, rows in clips.items():
        for c in rows:
            c["short"] = coverage.first_seconds(c["motion"], fps, args.seconds)
            by_content[c["content"]][split].append(c)
    unknown = sorted((only or set()) - set(by_content))
    if unknown:
        ap.error(f"--contents: no such content in the data: {', '.join(unknown)}")

    # The recogniser: contents with at least 3 train clips.
    trainable = sorted(k for k, v in by_content.items() if len(v["train"]) >= 3)
    x_train, y_train = [], []
    for k in trainable:
        for c in by_content[k]["train"]:
            x_train.append(coverage.clip_features(c["short"]))
            y_train.append(k)
    recognizer = coverage.Recognizer.fit(np.array(x_train), y_train)

    def named(motions):
        """What the recogniser calls each motion."""
        return list(recognizer.predict(np.array([coverage.clip_features(m) for m in motions]))) if motions else []

    # The sentence each content is generated from; contents asked for by one sentence (Bandai's
    # "dance-short" and the others' "dance") count as one action for recognition: the model is
    # given the same words for both. --own-label-only is the reading before (2026-12-25).
    readable = lambda t: not model.repertoire_check(t)["outside"]  # noqa: E731
    texts = {k: coverage.content_text(v["train"] or v["test"], readable) for k, v in by_content.items()}
    groups = coverage.same_text_groups(texts)

    def accuracy(names, content, own_label_only=args.own_label_only):
        if content not in trainable or not names:
            return None
        accepted = {content} if own_label_only else set(groups[content])
        return float(np.mean([n in accepted for n in names]))

    def signatures(motions, content):
        out = [coverage.signature(m, content) for m in motions]
        return [s[2] for s in out if s is not None], [s[1] for s in out if s is not None]

    rows = []
    for content in sorted(by_content, key=lambda k: (-len(by_content[k]["train"]), k)):
        if only and content not in only:
            continue
        v = by_content[content]
        datasets = sorted({c["dataset"] for c in v["train"] + v["test"]})
        minutes = sum(c["motion"].seconds for c in v["train"] + v["test"]) / 60.0
        real = [c["short"] for c in v["test"]]
        recon = [sinc.reconstruct(m, model) for m in real]
        text = texts[content]
        gen_seconds = generated_seconds([c["short"] for c in v["train"] or v["test"]], args)
        generated_all = sinc.generate(text, seconds=gen_seconds, samples=max(args.samples, args.recognition_samples),
                                      seed=args.seed, model=model, foot_lock=not args.no_foot_lock, allow_unknown=True)
        generated = generated_all[:args.samples]
        real_train_sig, _ = signatures([c["short"] for c in v["train"]], content)
        real_sig, real_vals = signatures(real, content)
        recon_sig, recon_vals = signatures(recon, content)
        gen_sig, gen_vals = signatures(generated, content)
        real_names = named(real)
        acc_real, acc_recon = accuracy(real_names, content), accuracy(named(recon), content)
        # One pass of the recogniser over every generated sample (the first --samples are the signature's).
        gen_names = named(generated_all)
        acc_gen = accuracy(gen_names[:args.recognition_samples], content)
        acc_gen_signature_samples = accuracy(gen_names[:args.samples], content)
        acc_gen_own_label = accuracy(gen_names[:args.recognition_samples], content, own_label_only=True)
        acc_real_own_label = accuracy(real_names, content, own_label_only=True)
        judged = len(v["train"]) >= MIN_JUDGED_CLIPS
        family = coverage.FAMILY.get(content)
        ok_gen = (acc_gen is not None and acc_real is not None and acc_gen >= 0.7 * acc_real
                  and (family is None or sum(gen_sig) >= 2))
        # Kept: of the test clips whose real motion shows the signature, those whose reconstruction does.
        recon_kept = [r for real_ok, r in zip(real_sig, recon_sig) if real_ok]
        ok_recon = family is None or (bool(recon_kept) and rate(recon_kept) >= 0.8)
        rows.append({
            "content": content, "datasets": datasets, "train_clips": len(v["train"]), "test_clips": len(v["test"]),
            "minutes": minutes, "text": text, "family": family, "generated_seconds": gen_seconds,
            "signature_real_train": rate(real_train_sig), "signature_real_test": rate(real_sig),
            "signature_reconstructed": rate(recon_sig), "signature_reconstructed_kept": rate(recon_kept),
            "signature_generated": rate(gen_sig),
            "signature_counts": {"real_train": fmt_rate(real_train_sig), "real_test": fmt_rate(real_sig),
                                 "reconstructed": fmt_rate(recon_sig), "reconstructed_kept": fmt_rate(recon_kept),
                                 "generated": fmt_rate(gen_sig)},
            "figure_real_test_median": float(np.median(real_vals)) if real_vals else None,
            "figure_reconstructed_median": float(np.median(recon_vals)) if recon_vals else None,
            "figure_generated": gen_vals,
            "accuracy_real": acc_real, "accuracy_reconstructed": acc_recon, "accuracy_generated": acc_gen,
            "accuracy_generated_first_samples": acc_gen_signature_samples, "recognition_samples": args.recognition_samples,
            "recognition_group": list(groups[content]), "accuracy_real_own_label": acc_real_own_label,
            "accuracy_generated_own_label": acc_gen_own_label,
            "generated_recognised_as": dict(collections.Counter(gen_names[:args.recognition_samples]).most_common()),
            "judged": judged, "passes": bool(judged and ok_gen and ok_recon),
        })
        print(f"{content:32s} train {len(v['train']):4d} test {len(v['test']):3d}  acc {fmt_acc(acc_real)}/"
              f"{fmt_acc(acc_recon)}/{fmt_acc(acc_gen)}  sig {fmt_rate(real_sig)} {fmt_rate(recon_sig)} "
              f"{fmt_rate(gen_sig)}  {'PASS' if rows[-1]['passes'] else ('fail' if judged else '(under 8)')}  "
              f"generated named {rows[-1]['generated_recognised_as']}", file=sys.stderr)

    judged = [r for r in rows if r["judged"]]
    summary = {"model": args.label or args.model or "default", "samples": args.samples, "seconds": args.seconds,
               "length": args.length,
               "foot_lock": not args.no_foot_lock, "judged_contents": len(judged),
               "passing_contents": sum(r["passes"] for r in judged),
               "recognizer_classes": len(trainable),
               "recognizer_mean_real_test_accuracy": float(np.mean([r["accuracy_real"] for r in rows
                                                                    if r["accuracy_real"] is not None]))}
    length = (f"as long as its real clips (median, 1 to {args.seconds:g} s)" if args.length == "real"
              else f"{args.seconds:g} s each")
    lines = [
        f"Model `{summary['model']}`, {args.samples} samples per content for the signature, {length}, "
        f"{args.recognition_samples} for the recogniser (seed {args.seed}, "
        f"foot lock {'on' if summary['foot_lock'] else 'off'}). Recogniser: {len(trainable)} classes, mean accuracy "
        f"on real test clips {summary['recognizer_mean_real_test_accuracy']:.2f}. **{summary['passing_contents']} of "
        f"{summary['judged_contents']}** contents with >= {MIN_JUDGED_CLIPS} train clips pass.",
        "",
        "| content | data | train / test clips | min | text generated | family | signature real train / test "
        "| reconstructed: kept (all) | generated | recognised real / recon / gen | pass |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        s = r["signature_counts"]
        verdict = "yes" if r["passes"] else ("no" if r["judged"] else "(< 8 clips)")
        lines.append(f"| {r['content']} | {', '.join(r['datasets'])} | {r['train_clips']} / {r['test_clips']} | "
                     f"{r['minutes']:.1f} | {r['text']} | {r['family'] or '-'} | {s['real_train']} / {s['real_test']} | "
                     f"{s['reconstructed_kept']} ({s['reconstructed']}) | {s['generated']} | {fmt_acc(r['accuracy_real'])} / "
                     f"{fmt_acc(r['accuracy_reconstructed'])} / {fmt_acc(r['accuracy_generated'])} | {verdict} |")
    table = "\n".join(lines) + "\n"
    print(table)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(table)
    if args.update:
        with open(args.update) as f:
            doc = f.read()
        begin, end = f"<!-- coverage: {summary['model']} -->", f"<!-- end coverage: {summary['model']} -->"
        if begin not in doc or end not in doc:
            sys.exit(f"coverage: {args.update} has no '{begin}' ... '{end}' markers")
        head, rest = doc.split(begin, 1)
        with open(args.update, "w") as f:
            f.write(head + begin + "\n" + table + rest[rest.index(end):])
    if args.json:
        os.makedirs(os.path.dirname(args.json) or ".", exist_ok=True)
        with open(args.json, "w") as f:
            json.dump({"summary": summary, "rows": rows}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
