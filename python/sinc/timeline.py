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

import numpy as np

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
    # the core's rule for entries naming no track (a path is this module's, applied after the core)
    for d, track in zip(out, _native.timeline_tracks(_without_paths(out))):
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
    allow_unknown: as in sinc.generate, per entry text (SincWarning for partly unknown text).
    An entry may carry a ground "path" ([[x, y], ...], as sinc.generate's) walked over its span;
    what comes before and after it moves with it. Entries with paths may not overlap in time."""
    from .api import check_seed, load_model, warn_outside_repertoire, warn_unknown_words
    entries = normalize_entries(entries)
    if model is None:
        model = load_model()
    with_paths = [e for e in entries if e.get("path") is not None]
    if with_paths:
        _check_entry_paths(with_paths)
    core_entries = _without_paths(entries)

    def run(lock: bool):
        return _native.generate_timeline(model, core_entries, float(seconds or 0.0), int(samples), check_seed(seed),
                                         bool(mean), lock, -1.0 if blend_seconds is None else float(blend_seconds),
                                         bool(allow_unknown))

    results = run(bool(foot_lock) and not with_paths)
    if with_paths:
        # As sinc.generate with a path: the warp first, then foot lock with the contacts of the
        # model's own foot lock on the same samples.
        locked = run(True) if foot_lock else [None] * len(results)
        for r, l in zip(results, locked):
            m = r["motion"]
            for e in sorted(with_paths, key=lambda e: float(e["start"])):
                m = _along_path(m, e)
            r["motion"] = _native.foot_lock(m, _native.foot_contact_labels(l["motion"])) if l is not None else m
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


def _without_paths(entries: list) -> list:
    """The entries as the core reads them: a "path" is this module's (applied after the core)."""
    return [{k: v for k, v in e.items() if k != "path"} for e in entries]


def _check_entry_paths(entries: list) -> None:
    """Entries with a path: each path valid, their spans apart (one body, one place at a time)."""
    from .control import _points
    spans = []
    for e in entries:
        _native.validate_path(_points(e["path"], f"entry '{e['text']}' path"))
        spans.append((float(e["start"]), float(e["end"]), e["text"]))
    spans.sort()
    for (s0, e0, t0), (s1, _e1, t1) in zip(spans, spans[1:]):
        if s1 < e0 - 1e-9:
            raise SincError(f"timeline: entries '{t0}' and '{t1}' both have a path and overlap in time "
                            f"({s1:g} s < {e0:g} s); one path at a time")


def _turn_and_move(m, yaw: float, pivot, target):
    """The motion turned by yaw about Z through the ground point `pivot`, which lands on `target`."""
    from .control import placed, rotation_about_z
    offset = np.array([target[0], target[1], 0.0]) - rotation_about_z(yaw) @ np.array([pivot[0], pivot[1], 0.0])
    return placed(m, yaw, offset)


def _along_path(m, entry: dict):
    """The timeline motion with the entry's span laid along its path (root warping, no foot lock);
    what comes before and after moves rigidly with the span's first and last frames."""
    from .control import follow_path
    fps = m.fps
    a = int(np.clip(round(float(entry["start"]) * fps), 0, m.frames - 1))
    b = int(np.clip(round(float(entry["end"]) * fps), a + 1, m.frames - 1))
    span = m.slice(a, b + 1)
    span.text = entry["text"]
    warped = follow_path(span, entry["path"], foot_lock=False)
    turn = _native.facing_headings(warped) - _native.facing_headings(span)  # per frame of the span
    span_xy, warped_xy = np.asarray(span.trans)[:, :2], np.asarray(warped.trans)[:, :2]
    parts = []
    if a > 0:
        before = _turn_and_move(m.slice(0, a + 1), float(turn[0]), span_xy[0], warped_xy[0])
        parts.append((np.asarray(before.poses)[:-1], np.asarray(before.trans)[:-1]))
    parts.append((np.asarray(warped.poses), np.asarray(warped.trans)))
    if b < m.frames - 1:
        after = _turn_and_move(m.slice(b, m.frames), float(turn[-1]), span_xy[-1], warped_xy[-1])
        parts.append((np.asarray(after.poses)[1:], np.asarray(after.trans)[1:]))
    return _native.Motion(np.concatenate([p for p, _ in parts]), np.concatenate([t for _, t in parts]), fps)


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
