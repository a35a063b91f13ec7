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
                     foot_lock: bool = True):
    """Motions for the actions. For method "compose" with explicit per-action parts (the user's
    toggles) each action is generated alone and the results composited with those parts;
    otherwise the native method runs as is. foot_lock pins the feet where the model predicts
    contact (off: the model's raw legs). Returns (text, motions)."""
    import sinc
    actions = [a.strip() for a in actions if a and a.strip()]
    if not actions:
        raise sinc.SincError("actions: add at least one action with some text")
    model = sinc.load_model(model_path or None)
    if threads and hasattr(sinc._native, "set_num_threads"):
        sinc._native.set_num_threads(int(threads))
    text = sinc.join_actions(actions, "at_the_same_time") if len(actions) > 1 else actions[0]
    if method != "compose" or parts is None or len(actions) == 1:
        return text, sinc.generate(actions, seconds, samples, seed, method, model=model, mean=mean,
                                   foot_lock=foot_lock)
    named = [{n: bool(v) for n, v in zip(sinc.PART_NAMES, p)} for p in parts]
    for action, p in zip(actions, named):
        if not any(p.values()):
            raise sinc.SincError(f"parts: '{action}' has no body part selected")
    singles = [sinc.generate([a], seconds, samples, seed + 7919 * k, "sinc", model=model, mean=mean,
                             foot_lock=foot_lock)
               for k, a in enumerate(actions)]
    motions = []
    for s in range(samples):
        result, result_parts = singles[0][s], named[0]
        for k in range(1, len(actions)):
            result = sinc.compose(result, singles[k][s], result_parts, named[k])
            result_parts = {n: result_parts[n] or named[k][n] for n in sinc.PART_NAMES}
        result.text = text
        result.unknown_words = [w for m in singles for w in getattr(m[s], "unknown_words", [])]
        result.outside_repertoire = [o for m in singles for o in getattr(m[s], "outside_repertoire", [])]
        motions.append(result)
    return text, motions
