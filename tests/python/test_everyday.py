"""Everyday prompts (sinc.everyday) and the signatures that judge them (sinc.coverage): each
signature first on real clips, then the shipped model's pass rate, and the repertoire warning
for actions no clip shows."""
import collections
import os
import warnings

import pytest

import sinc
from sinc import coverage, everyday

# The shipped model's rate on everyday.PROMPTS (scripts/everyday.py; docs/COVERAGE.md). A guard
# against regressions: the target is 80 %.
SHIPPED_MIN_PASSING = 26  # 28 of 29 pass with the 2026-12-25 default (27 with 2026-12-21h, 24 with 2026-12-21c to 2026-12-21e)


@pytest.fixture(scope="module")
def real_clips(tmp_path_factory):
    """Train clips of HDM05 and cmu-extra, from the built dataset or built here from the archives."""
    data = os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"), "dataset-20fps.bin")
    if not os.path.exists(data):
        from sinc import cli
        data = str(tmp_path_factory.mktemp("data") / "hdm05-cmuextra-20fps.bin")
        assert cli.main(["data", "build", "--datasets", "hdm05,cmuextra", "--out", data, "--quiet"]) == 0
    clips = collections.defaultdict(list)
    for c in sinc.dataset_clips(data, split="train"):
        if c["dataset"] in ("hdm05", "cmuextra"):
            clips[c["content"]].append(c["motion"].slice(0, min(c["motion"].frames, 100)))
    return clips


def test_signatures_pass_on_real_clips_of_their_family_and_fail_on_others(real_clips):
    checked = 0
    for content, motions in real_clips.items():
        family = coverage.FAMILY.get(content)
        if family is None or len(motions) < 5:
            continue
        passed = [coverage.signature(m, content)[2] for m in motions]
        assert sum(passed) >= 0.55 * len(passed), (content, family, sum(passed), len(passed))
        checked += 1
    assert checked >= 8
    # ... and they tell families apart: real squats do not lie or put a hand on the floor, real
    # kicks do not leave the floor with both feet, real lie-downs do not kick.
    sig = coverage.SIGNATURES
    for content, family in [("squat1Reps", "lie"), ("kickLFront1Reps", "airborne"), ("lieDownFloor", "kick"),
                            ("squat1Reps", "fast_wrist"), ("squat1Reps", "floor_reach"),
                            ("throwBasketball", "floor_reach")]:
        motions = real_clips[content]
        rate = sum(sig[family].passes(sig[family].measure(coverage.positions(m), m.fps)) for m in motions) / len(motions)
        assert rate < 0.2, (content, family, rate)


def test_generated_samples_are_as_long_as_the_real_clips_they_are_recognised_against(real_clips):
    """The coverage generates each content as long as its real clips (ACTOR's protocol): HDM05's
    arm rotations are under 1.5 s, so they get the 1 s floor or their own length, never 5 s."""
    rotations = [m.seconds for m in real_clips["rotateArmsBothBackward1Reps"]]
    seconds = coverage.generation_seconds(rotations, longest=5.0)
    assert 1.0 <= seconds <= 1.5 and seconds == pytest.approx(max(1.0, sorted(rotations)[len(rotations) // 2]), abs=0.2)
    assert coverage.generation_seconds([7.0, 9.0, 12.0], longest=5.0) == 5.0
    assert coverage.generation_seconds([0.4, 0.5, 0.6], longest=5.0) == 1.0
    assert coverage.generation_seconds([2.0, 3.0, 10.0], longest=5.0) == 3.0
    with pytest.raises(ValueError, match="no real clips"):
        coverage.generation_seconds([], longest=5.0)


def test_everyday_prompts_are_inside_the_repertoire_and_the_others_warn(model):
    for actions, _families in everyday.PROMPTS:
        for a in actions:
            assert model.repertoire_check(a)["outside"] == [], a
    named = everyday.outside_warnings(model)
    assert named["do a handstand"] == ["handstand"]
    assert named["ride a bicycle"] == ["ride", "bicycle"]
    assert all(named.values()), named


def test_repertoire_warning_names_the_nearest_known_actions(model):
    with pytest.warns(sinc.SincWarning, match="outside the model's repertoire.*nearest actions it knows"):
        m = sinc.generate(["walk forward", "do a handstand"], seconds=2, model=model)[0]
    (o,) = m.outside_repertoire
    assert o["text"] == "do a handstand" and o["outside"] == ["handstand"] and len(o["nearest"]) == 3
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a known action warns of nothing
        sinc.generate(["jump"], seconds=2, model=model)


def test_shipped_model_passes_its_share_of_everyday_prompts(model):
    rows = everyday.run(samples=3, seed=0, model=model)
    passed = [" + ".join(r["actions"]) for r in rows if r["passes"]]
    assert len(rows) >= 20
    assert len(passed) >= SHIPPED_MIN_PASSING, passed


def test_a_content_is_generated_from_the_plain_text_the_model_can_read():
    clips = [{"texts": ["dance, attitude or arabesque, jete en tourant"], "style": ""}] * 4 + \
            [{"texts": ["dance", "do a dance"], "style": ""}] * 2 + \
            [{"texts": ["dance happily", "dance"], "style": "happy"}]
    known = {"dance", "do", "a", "happily"}
    readable = lambda text: all(w.strip(",") in known for w in text.split())  # noqa: E731
    assert coverage.content_text(clips) == "dance, attitude or arabesque, jete en tourant"  # the most common
    assert coverage.content_text(clips, readable) == "dance"
    # no plain text the model can read: the most common plain one all the same
    assert coverage.content_text(clips[:4], readable) == "dance, attitude or arabesque, jete en tourant"
    # only styled clips: the plain second sentence of the first
    assert coverage.content_text(clips[6:], readable) == "dance"


def test_contents_asked_for_by_one_sentence_are_one_recognition_group():
    groups = coverage.same_text_groups({"dance": "dance", "dance-short": "Dance ", "bow": "bow",
                                        "walk": "walk forward"})
    assert groups["dance"] == groups["dance-short"] == ("dance", "dance-short")
    assert groups["bow"] == ("bow",)
    assert groups["walk"] == ("walk",)
