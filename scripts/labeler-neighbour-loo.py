#!/usr/bin/env python3
"""Leave-one-out check of the labeler's word-vector neighbours (docs/LABELER.md).

Each single-word action/object of the lexicon (native/src/text/labeler_lexicon.cpp) is labelled
from its k nearest OTHER lexicon words, exactly as the labeler labels an unknown word (unit
mean of the inflections' vectors, similarity-weighted mean profile, majority limb mode),
and compared with its own profile's part set. Needs numpy (Debian python3-numpy).

    /usr/bin/python3 scripts/labeler-neighbour-loo.py [models/word-vectors-100d.bin]
"""
import struct
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent


def load_store(path):
    b = Path(path).read_bytes()
    assert b[:8] == b"SINCWVEC", "not a SINCWVEC file"
    count, _words_bytes = struct.unpack("<II", b[16:24])
    pos, words = 24, []
    for _ in range(count):
        n = b[pos]
        words.append(b[pos + 1:pos + 1 + n].decode())
        pos += 1 + n
    vecs = np.frombuffer(b[pos:pos + count * 200], dtype="<f2").astype(np.float32).reshape(count, 100)
    return {w: i for i, w in enumerate(words)}, vecs


def lexicon_entries():
    src = (ROOT / "native/src/text/labeler_lexicon.cpp").read_text()
    out = []
    for table in ("kActions", "kObjects"):
        body = src.split(table + ' = R"(')[1].split(')"')[0]
        for line in body.strip().splitlines():
            f = [x.strip() for x in line.split("|")]
            flags = f[2] if len(f) > 2 else ""
            if len(f[0].split()) == 1 and "l" not in flags:
                out.append((f[0], [float(x) for x in f[1].split()]))
    return out


def forms(w):
    bases, n = [w], len(w)
    if n > 5 and w.endswith("ing"):
        bases += [w[:-3], w[:-3] + "e"]
    if n > 4 and w.endswith("ed"):
        bases += [w[:-2], w[:-1]]
    if n > 3 and w.endswith("s"):
        bases.append(w[:-1])
    fs = set()
    for b in bases:
        fs |= {b, b + "s", b + "ing", b + "ed"}
        if b.endswith("e"):
            fs |= {b[:-1] + "ing", b + "d"}
        if len(b) >= 3:
            fs |= {b + b[-1] + "ing", b + b[-1] + "ed"}
    return fs


def parts_of(p):
    g, t, a, am, l, lm = p
    ra, la = (a, a) if am == 2 else (min(a, 0.65), a * 0.45)
    rl, ll = (l, l) if lm == 2 else (min(l, 0.65), l * 0.45)
    return np.array([g, t, la, ra, ll, rl]) >= 0.5


def main():
    index, vecs = load_store(sys.argv[1] if len(sys.argv) > 1 else ROOT / "models/word-vectors-100d.bin")

    def sense(w, average):
        fs = forms(w) if average else {w}
        vs = [vecs[index[f]] / np.linalg.norm(vecs[index[f]]) for f in fs if f in index]
        m = np.mean(vs, 0)
        return m / np.linalg.norm(m)

    entries = [(w, p) for w, p in lexicon_entries() if w in index]
    truth = np.stack([parts_of(p) for _, p in entries])
    print(f"{len(entries)} lexicon words with vectors")
    print(f"majority guess per part: {(truth == (truth.mean(0) >= 0.5)).mean():.3f}")
    for average in (False, True):
        m = np.stack([sense(w, average) for w, _ in entries])
        sims = m @ m.T
        np.fill_diagonal(sims, -9)
        for k in (1, 3, 5, 7, 10):
            acc = []
            for i in range(len(entries)):
                top = np.argsort(-sims[i])[:k]
                ws = sims[i, top]
                ps = np.array([entries[j][1] for j in top])
                avg = (ws[:, None] * ps).sum(0) / ws.sum()
                am = 1 if (ws * (ps[:, 3] == 1)).sum() * 2 > ws.sum() else 2
                lm = 1 if (ws * (ps[:, 5] == 1)).sum() * 2 > ws.sum() else 2
                pred = parts_of([avg[0], avg[1], avg[2], am, avg[4], lm])
                acc.append((pred == truth[i]).mean())
            print(f"{'inflection mean' if average else 'word itself    '} k={k:2d}: {np.mean(acc):.3f}")


if __name__ == "__main__":
    main()
