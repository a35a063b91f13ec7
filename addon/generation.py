"""Generation for the add-on: plain functions over the `sinc` API, no bpy (safe in a thread)."""
from __future__ import annotations

from typing import Sequence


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
        motions.append(result)
    return text, motions
