"""What the shipped default model must keep doing (issue "Motion that steps", "Must show"), on a
few seeded samples: walks step, go backwards and turn; arms do what the text says; squats drop
no faster than people do. Thresholds are the issue's, or set from real mocap (see each test).

Before shipping a new model: SINC_CANDIDATE_MODEL=path/model.sinc pytest tests/python/test_shipped_model.py
tests/python/test_timeline.py (the `model` fixture of conftest.py loads it)."""
import os

import numpy as np
import pytest

import sinc

SAMPLES = 4


def _gait(model, text, foot_lock, samples=SAMPLES):
    motions = sinc.generate(text, seconds=5, samples=samples, seed=0, model=model, foot_lock=foot_lock)
    figures = [sinc.gait_figures(m) for m in motions]
    return {k: float(np.mean([abs(f[k]) if k == "turn_deg" else f[k] for f in figures]))
            for k in ("thigh_swing_deg", "cadence", "stance_slip", "travel_along_facing_m", "turn_deg")}


@pytest.mark.parametrize("text", ["walk forward", ["walk forward", "wave with the right hand"]])
def test_walks_step(model, text):
    free = _gait(model, text, foot_lock=False)
    assert free["thigh_swing_deg"] >= 10.0 and 1.5 <= free["cadence"] <= 2.3, free
    assert free["stance_slip"] <= 0.3, free
    assert _gait(model, text, foot_lock=True)["stance_slip"] <= 0.15


def test_walk_backwards_goes_backwards_and_circles_turn(model):
    assert _gait(model, "walk backwards", foot_lock=True)["travel_along_facing_m"] <= -1.0
    assert _gait(model, "walk in a circle", foot_lock=True)["turn_deg"] >= 180.0


def _wrists_above_shoulders(motion):
    p = sinc.forward_kinematics(motion)
    return np.mean(p[:, 20, 2] > p[:, 16, 2]), np.mean(p[:, 21, 2] > p[:, 17, 2])  # left, right


def test_arms_do_what_the_text_says(model):
    # Over 16 samples: the right hand alone in every one, both hands in at least 14. A sampled
    # model raises one arm for "both hands" now and then (the shipped models: 45-48 of 48); a
    # rate over 16 says more of that than "none in the first 4" did, which an 8 % outlier rate
    # passes two times in three.
    for m in sinc.generate("wave with the right hand", seconds=4, samples=16, seed=0, model=model):
        left, right = _wrists_above_shoulders(m)
        assert right > 0.3 and left < 0.2, (left, right)
    both = [_wrists_above_shoulders(m) for m in sinc.generate("raise both hands", seconds=4, samples=16, seed=0, model=model)]
    assert sum(left > 0.3 and right > 0.3 for left, right in both) >= 14, both


def test_squats_drop_no_faster_than_people(model):
    # Real squats (HDM05 squat1Reps, 48 takes at 20 fps): the pelvis' fastest descent is 1.38 m/s
    # median and 2.07 at most; 2.5 m/s leaves a margin. A squat that slams down faster (the
    # 2026-12-18b candidate's: 3.3 m/s) fails the timeline's walk -> squat continuity test.
    # Depth: real squats drop the pelvis 0.50 m (median); every sample must drop visibly.
    drops = []
    for m in sinc.generate("squat", seconds=3, samples=8, seed=0, model=model, foot_lock=False):
        z = np.asarray(m.trans)[:, 2]
        drops.append(z[:5].mean() - z.min())
        assert drops[-1] >= 0.1, "the squat does not drop"
        assert -(np.diff(z) * m.fps).min() <= 2.5, "the squat drops faster than any real squat"
    assert np.median(drops) >= 0.15, drops


def test_config_txt_describes_the_shipped_weights():
    # models/default/config.txt is what a reader (and the add-on bundle) sees of the model: it
    # must be the weights' own config, e.g. their root-velocity frame (sinc-train once wrote the
    # command line's config there, without "root_velocity heading", for a resumed heading run).
    from conftest import ROOT
    with open(os.path.join(ROOT, "models", "default", "config.txt")) as f:
        text = f.read()
    written = dict(line.split(" ", 1) for line in text.splitlines() if line.strip())
    shipped = sinc.load_model(None).config
    assert written.get("root_velocity", "world") == shipped["root_velocity"] == "heading"
    for key in ("latent_dim", "ff_size", "decoder_layers", "contact_outputs", "max_frames"):
        assert int(written[key]) == shipped[key], key
