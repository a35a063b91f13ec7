"""Everyday prompts in our own wording, with what each must show (sinc.coverage signatures).

Each prompt lists the families its motion must pass (all of them, in at least 2 of 3 samples);
prompts for actions no training clip shows must get the repertoire warning instead.
``scripts/everyday.py`` prints the table; tests/python/test_everyday.py checks it.
"""
from __future__ import annotations

import warnings

from . import coverage

# (prompt or actions, families that must pass)
PROMPTS = [
    (["jump up and down"], ["airborne"]),
    (["hop forward"], ["airborne"]),
    (["jump", "raise both hands"], ["airborne", "both_hands_up"]),
    (["kick with the left foot"], ["kick"]),
    (["do a kick"], ["kick"]),
    (["lie down on the floor"], ["lie"]),
    (["crouch down"], ["low"]),
    (["squat", "wave with the right hand"], ["low", "right_hand_up"]),
    (["stand still"], ["still"]),
    (["stand still", "wave with the left hand"], ["still", "left_hand_up"]),
    (["bow politely"], ["bow"]),
    (["throw a ball"], ["fast_wrist"]),
    (["punch forward"], ["fast_wrist"]),
    (["throw punches like a boxer"], ["fast_wrist"]),
    (["dance"], ["dance"]),
    (["jog in a circle"], ["turn"]),
    (["walk forward", "wave with the right hand"], ["travel", "right_hand_up"]),
    (["run forward", "raise both hands"], ["travel", "both_hands_up"]),
    (["walk backwards"], ["travel"]),
    (["sidestep to the right"], ["travel"]),
    (["sneak forward"], ["travel"]),
    (["reach up with the right hand"], ["right_hand_up"]),
    (["touch the left elbow to the right knee"], ["elbow_knee"]),
    (["rotate both arms backwards"], ["both_hands_up"]),
    (["sit down"], ["seated"]),
    (["do a cartwheel"], ["inverted"]),
    (["crawl on all fours"], ["low_pelvis"]),
    (["fall down"], ["lie"]),
    (["get up off the floor"], ["rise"]),
]

# Actions no clip of the training data shows: the model must say so (SincWarning).
OUTSIDE = ["do a handstand", "ride a bicycle", "play the guitar", "juggle three balls", "skateboard down the street"]


def run(samples: int = 3, seed: int = 0, model=None, foot_lock: bool = True) -> list[dict]:
    """One row per prompt: its samples' figures per family and whether it passes."""
    from .api import generate
    rows = []
    for actions, families in PROMPTS:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            motions = generate(actions, seconds=5.0, samples=samples, seed=seed, model=model, foot_lock=foot_lock)
        per_family = {}
        for family in families:
            s = coverage.SIGNATURES[family]
            values = [s.measure(coverage.positions(m), m.fps) for m in motions]
            per_family[family] = {"values": values, "passes": sum(s.passes(v) for v in values)}
        ok = all(f["passes"] * 3 >= 2 * samples for f in per_family.values())
        rows.append({"actions": actions, "families": per_family, "passes": ok})
    return rows


def outside_warnings(model=None) -> dict[str, list[str]]:
    """For each OUTSIDE prompt, the words the repertoire warning names (empty: no warning)."""
    from .api import generate
    out = {}
    for text in OUTSIDE:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            m = generate([text], seconds=2.0, samples=1, model=model)[0]
        named = [w for o in m.outside_repertoire for w in o["outside"]]
        out[text] = named if any("repertoire" in str(c.message) for c in caught) else []
    return out
