"""Generation for the add-on: plain functions over the `sinc` API, no bpy (safe in a thread)."""
from __future__ import annotations

from typing import Sequence


def timeline_entries(actions: Sequence[str], parts: Sequence[Sequence[bool]] | None, spans, auto) -> list[dict]:
    """Timeline entries of the panel's rows: (start, end, track) spans; rows whose parts the user
    pinned keep them, the others get the labeler's."""
    import sinc
    entries = []
    for k, (text, (start, end, track)) in enumerate(zip(actions, spans)):
        if not text or not text.strip():
            continue
        e = {"text": text.strip(), "start": float(start), "end": float(end), "track": int(track)}
        if parts is not None and auto is not None and not auto[k]:
            chosen = [n for n, v in zip(sinc.PART_NAMES, parts[k]) if v]
            if not chosen:
                raise sinc.SincError(f"parts: '{text}' has no body part selected")
            e["parts"] = chosen
        entries.append(e)
    if not entries:
        raise sinc.SincError("actions: add at least one action with some text")
    return entries


def generate_timeline_motions(entries, *, samples: int = 1, seed: int = 0, model_path: str | None = None,
                              threads: int | None = None, foot_lock: bool = True, seconds: float | None = None,
                              blend_seconds: float | None = None):
    """One continuous motion per sample for timeline entries. Returns (text, motions)."""
    import sinc
    model = sinc.load_model(model_path or None)
    if threads and hasattr(sinc._native, "set_num_threads"):
        sinc._native.set_num_threads(int(threads))
    motions = sinc.generate_timeline(entries, seconds=seconds, samples=samples, seed=seed, model=model,
                                     foot_lock=foot_lock, blend_seconds=blend_seconds)
    return motions[0].text, motions


def generate_motions(actions: Sequence[str], parts: Sequence[Sequence[bool]] | None = None, *,
                     seconds: float = 5.0, samples: int = 1, seed: int = 0, method: str = "sinc",
                     model_path: str | None = None, threads: int | None = None, mean: bool = False,
                     foot_lock: bool = True, path=None, waypoints=None, targets=None, keys=None):
    """Motions for the actions. For method "compose" with explicit per-action parts (the user's
    toggles) each action is generated alone and the results composited with those parts;
    otherwise the native method runs as is. foot_lock pins the feet where the model predicts
    contact (off: the model's raw legs); path: a ground path [[x, y], ...] walked over the clip
    (sinc.control); waypoints: [{"time", "position"}]; targets: [{"joint", "start", "end",
    "position"}]; keys: [{"time", "joints", "world"}]. Returns (text, motions)."""
    import sinc
    actions = [a.strip() for a in actions if a and a.strip()]
    if not actions:
        raise sinc.SincError("actions: add at least one action with some text")
    model = sinc.load_model(model_path or None)
    if threads and hasattr(sinc._native, "set_num_threads"):
        sinc._native.set_num_threads(int(threads))
    text = sinc.join_actions(actions, "at_the_same_time") if len(actions) > 1 else actions[0]
    named = None
    if method == "compose" and parts is not None and len(actions) > 1:
        named = [{n: bool(v) for n, v in zip(sinc.PART_NAMES, p)} for p in parts]
    # One compose implementation (the core's): the same actions, seed and parts give the same
    # motion here as through the API and the command line.
    return text, sinc.generate(actions, seconds, samples, seed, method, model=model, mean=mean,
                               foot_lock=foot_lock, parts=named, path=path, waypoints=waypoints, targets=targets,
                               keys=keys)
