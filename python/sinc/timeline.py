"""Timelines: actions placed in space and time, on tracks, as one continuous motion.

    shot = [{"text": "walk forward", "start": 0, "end": 8},
            {"text": "wave with the right hand", "start": 2, "end": 4, "track": 1}]
    motion = sinc.generate_timeline(shot)[0]
    sinc.write_timeline_strip(motion, "shot.png")

Each entry is generated alone (in 5 s windows when longer) and given the body parts the labeler
finds in its text (or its own ``parts``); legs, root and global orientation move as one unit
from the most recently started entry that involves them; transitions cross-fade over
``blend_seconds`` (0.5 s by default: about a step, long enough to hide a change of gait phase,
short enough to keep an action's timing); the root is integrated so no boundary jumps.
"""
from __future__ import annotations

import json
import os
from typing import Iterable, Sequence

from . import _native
from ._native import SincError

EntryLike = "dict | Sequence"


def normalize_entries(entries: Iterable) -> list[dict]:
    """Entries as dicts {text, start, end, track, parts}: accepts dicts or (text, start, end[, track]) tuples;
    missing tracks are assigned so that entries overlapping in time land on different tracks."""
    out = []
    for i, e in enumerate(entries):
        if isinstance(e, dict):
            d = dict(e)
        elif isinstance(e, (list, tuple)) and 3 <= len(e) <= 4 and isinstance(e[0], str):
            d = {"text": e[0], "start": e[1], "end": e[2]}
            if len(e) == 4:
                d["track"] = e[3]
        else:
            raise SincError(f"entries[{i}]: give a dict with text, start, end (or a (text, start, end) tuple)")
        out.append(d)
    if not out:
        raise SincError("timeline: no entries")
    for d, track in zip(out, _native.timeline_tracks(out)):  # the core's rule for entries naming none
        d["track"] = track
    return out


def load_timeline(path: str) -> tuple[list[dict], dict]:
    """A JSON timeline file: {"entries": [...], "seconds": 10, "seed": 0, "blend_seconds": 0.5}
    or a plain list of entries. Returns (entries, options)."""
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except OSError as exc:
        raise SincError(f"{path}: cannot read timeline ({exc.strerror})") from None
    except UnicodeDecodeError as exc:
        raise SincError(f"{path}: not a UTF-8 text file (byte {exc.start}: {exc.reason})") from None
    except (json.JSONDecodeError, RecursionError) as exc:
        raise SincError(f"{path}: not valid JSON: {exc}") from None
    if isinstance(data, list):
        data = {"entries": data}
    if not isinstance(data, dict) or not isinstance(data.get("entries"), list):
        raise SincError(f"{path}: expected a list of entries or an object with 'entries'")
    unknown = set(data) - {"entries", "seconds", "seed", "blend_seconds", "samples"}
    if unknown:
        raise SincError(f"{path}: unknown keys {sorted(unknown)}")
    options = {k: data[k] for k in ("seconds", "seed", "blend_seconds", "samples") if k in data}
    return normalize_entries(data["entries"]), options


def generate_timeline(entries: Iterable, seconds: float | None = None, samples: int = 1, seed: int = 0,
                      model=None, foot_lock: bool = True, mean: bool = False,
                      blend_seconds: float | None = None, allow_unknown: bool = False) -> list:
    """One continuous Motion per sample for the timeline. seconds: total length (None = the latest
    end). Each motion carries ``timeline`` (the entries), ``intervals`` ((start, end, [active
    entries])), ``entry_parts`` (the parts each entry was given), ``text``, ``unknown_words`` and
    ``outside_repertoire`` (as sinc.generate's).
    allow_unknown: as in sinc.generate, per entry text (SincWarning for partly unknown text)."""
    from .api import check_seed, load_model, warn_outside_repertoire, warn_unknown_words
    entries = normalize_entries(entries)
    if model is None:
        model = load_model()
    results = _native.generate_timeline(model, entries, float(seconds or 0.0), int(samples), check_seed(seed), bool(mean),
                                        bool(foot_lock), -1.0 if blend_seconds is None else float(blend_seconds),
                                        bool(allow_unknown))
    unknown = warn_unknown_words([e["text"] for e in entries], model)
    outside = warn_outside_repertoire([e["text"] for e in entries], model)
    motions = []
    for i, r in enumerate(results):
        m = r["motion"]
        m.timeline = entries
        m.intervals = r["intervals"]
        m.entry_parts = r["parts"]
        m.text = " | ".join(f"{e['text']} ({e['start']:g}-{e['end']:g} s)" for e in entries)
        m.sample = i
        m.unknown_words = unknown
        m.outside_repertoire = outside
        motions.append(m)
    return motions


def write_timeline_strip(motion, path: str, entries: Sequence | None = None, cell: int = 140, title: str = "") -> None:
    """A PNG strip with a cell at the middle of every interval (labelled with its time) and the
    entries drawn as bars per track on a time axis underneath."""
    entries = normalize_entries(entries if entries is not None else motion.timeline)
    seconds = motion.frames / motion.fps
    intervals = _native.timeline_intervals(entries, seconds)
    frames, labels = [], []
    for start, end, _active in intervals:
        for at in ((start + end) / 2,) if end - start < 3 else (start + (end - start) / 3, start + 2 * (end - start) / 3):
            frames.append(min(motion.frames - 1, int(round(at * motion.fps))))
            labels.append(f"{at:.1f}S")
    bars = [(int(e["track"]), float(e["start"]), float(e["end"]), str(e["text"])) for e in entries]
    _native.write_png_strip(motion, os.fspath(path), len(frames), cell, title, frames, labels, bars)
