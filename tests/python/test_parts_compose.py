"""Labeler and compositor through the package."""
import numpy as np
import pytest

import sinc


def test_label_parts_returns_six_scores_in_unit_range():
    parts = sinc.label_parts("wave with the right hand")
    assert list(parts) == ["global", "torso", "left_arm", "right_arm", "left_leg", "right_leg"]
    assert all(isinstance(v, float) and 0.0 <= v <= 1.0 for v in parts.values())
    assert parts["right_arm"] >= 0.5 and parts["left_arm"] < 0.5 and parts["left_leg"] < 0.5
    assert sinc.involved_parts(parts) == ["right_arm"] == sinc.involved_parts("wave with the right hand")


def test_unknown_verbs_get_graded_scores():
    # words outside the lexicon are scored by their nearest labelled neighbours: not all 0/1
    scores = [v for text in ("pirouette gracefully", "saunter", "juggle") for v in sinc.label_parts(text).values()]
    assert all(0.0 <= v <= 1.0 for v in scores)
    assert any(0.0 < v < 1.0 for v in scores)


def test_label_parts_legs_for_walking_and_errors():
    parts = sinc.label_parts("walk forwards")
    assert parts["left_leg"] >= 0.5 and parts["right_leg"] >= 0.5
    with pytest.raises(sinc.SincError, match="empty"):
        sinc.label_parts("   ")
    with pytest.raises(TypeError):
        sinc.label_parts(3)


def test_unknown_words_do_not_crash():
    assert set(sinc.label_parts("qwzx blorft")) == set(sinc.PART_NAMES)


def _moving(seed, frames=40):
    rng = np.random.default_rng(seed)
    poses = np.cumsum(rng.normal(scale=0.05, size=(frames, 22, 3)), axis=0)
    poses[:, 0] = [np.pi / 2, 0, 0]
    trans = np.column_stack([np.linspace(0, 1, frames), np.zeros(frames), np.full(frames, 0.95)])
    return sinc.Motion(poses, trans, 20)


def test_compose_takes_the_overlay_arm_and_the_base_legs():
    a, b = _moving(1, 40), _moving(2, 30)
    out = sinc.compose(a, b, ["global", "torso", "left_leg", "right_leg"], {"right_arm": True})
    assert out.frames == 30
    src = out.compose_info["joint_source"]
    for j in sinc.part_joints("right_arm"):
        assert src[j] == 1
    for j in sinc.part_joints("left_leg"):
        assert src[j] == 0
    # the overlay's right-arm local rotations survive (composition keeps local joint rotations)
    np.testing.assert_allclose(out.poses[:, 17], b.poses[:30, 17], atol=1e-9)


def test_compose_labels_texts_and_motion_text_attributes():
    a, b = _moving(3), _moving(4)
    out = sinc.compose(a, b, "walk forwards", "wave with the right hand")
    assert out.compose_info["overlay_parts"]["right_arm"]
    a.text, b.text = "walk forwards", "wave with the right hand"
    again = sinc.compose(a, b)
    np.testing.assert_allclose(again.poses, out.poses)
    assert again.text == "walk forwards + wave with the right hand"
    # label_parts' score dicts go straight into compose (thresholded at 0.5)
    scored = sinc.compose(a, b, sinc.label_parts("walk forwards"), sinc.label_parts("wave with the right hand"))
    np.testing.assert_allclose(scored.poses, out.poses)


def test_compose_errors_are_clear():
    a, b = _moving(5), _moving(6)
    with pytest.raises(sinc.SincError, match="parts_a"):
        sinc.compose(a, b)
    with pytest.raises(sinc.SincError, match="unknown body part"):
        sinc.compose(a, b, ["left_wing"], ["right_arm"])
    with pytest.raises(sinc.SincError, match="parts_b"):
        sinc.compose(a, b, ["left_arm"], [])
    with pytest.raises(sinc.SincError, match="score must be in"):
        sinc.compose(a, b, {"left_arm": 1.5}, ["right_arm"])
    with pytest.raises(sinc.SincError, match="trim"):
        sinc.compose(a, b, ["left_arm"], ["right_arm"], trim="middle")


def test_compose_real_walk_and_wave(walk_bvh, wave_bvh):
    walk, wave = sinc.load_bvh(walk_bvh, fps=20), sinc.load_bvh(wave_bvh, fps=20)
    out = sinc.compose(walk, wave, "walk", "wave with the right hand")
    j = out.joints()
    wrist_above_shoulder = (j[:, 21, 2] > j[:, 17, 2]).mean()
    assert wrist_above_shoulder > 0.2
    assert np.linalg.norm(out.trans[-1, :2] - out.trans[0, :2]) > 0.5


def test_text_helpers():
    assert sinc.gerund("run") == "running"
    assert sinc.join_actions(["walk", "wave"], "while") == "walk while waving"
    with pytest.raises(sinc.SincError, match="template"):
        sinc.join_actions(["a", "b"], "because")
