"""Gait figures, foot-contact labels and foot lock through the package, on real walks and on
the shipped model's output (issue "Motion that steps")."""
import math
import os

import numpy as np
import pytest

import sinc


def test_real_walk_steps(walk_bvh):
    walk = sinc.load_bvh(walk_bvh).resample(20.0)
    g = sinc.gait_figures(walk)
    assert 1.2 < g["cadence"] < 2.6, g
    assert g["thigh_swing_deg"] > 8.0, g
    assert g["stance_slip"] < 0.35, g
    assert g["travel_along_facing_m"] > 1.0, g  # a forward walk travels along its facing


def test_facing_headings_turn_with_the_body_and_match_the_gait_figures(walk_bvh):
    walk = sinc.load_bvh(walk_bvh).resample(20.0)
    h = sinc.facing_headings(walk)
    assert h.shape == (walk.frames,)
    # A real walk faces roughly along its own travel (the figures' frame-0 facing).
    path = np.asarray(walk.trans)[-1, :2] - np.asarray(walk.trans)[0, :2]
    assert abs(math.remainder(math.atan2(path[1], path[0]) - h[0], 2 * math.pi)) < math.radians(30)
    # Bent onto a 60 deg/s circle, the facing turns by the figures' turn_deg.
    bent = sinc.bent_onto_circle(walk, 60.0)
    turn = math.degrees(np.unwrap(sinc.facing_headings(bent))[-1] - np.unwrap(sinc.facing_headings(bent))[0])
    assert abs(turn - sinc.gait_figures(bent)["turn_deg"]) < 1.0
    assert abs(turn - 60.0 * (bent.frames - 1) / bent.fps) < 20.0


def test_real_wave_does_not_travel(wave_bvh):
    g = sinc.gait_figures(sinc.load_bvh(wave_bvh).resample(20.0))
    assert g["cadence"] < 0.5 and g["thigh_swing_deg"] < 5.0, g
    assert g["moving_frames"] == 0 or g["stance_slip"] < 1.5


def test_contact_labels_of_a_real_walk_alternate(walk_bvh):
    walk = sinc.load_bvh(walk_bvh).resample(20.0)
    c = sinc.foot_contact_labels(walk)
    assert c.shape == (walk.frames, 4) and set(np.unique(c)) <= {0.0, 1.0}
    left, right = c[:, 0], c[:, 1]
    assert 0.2 < left.mean() < 0.9 and 0.2 < right.mean() < 0.9
    assert np.count_nonzero(np.diff(left)) >= 4  # it lifts and plants again, repeatedly


def test_foot_lock_pins_a_gliding_foot(walk_bvh):
    walk = sinc.load_bvh(walk_bvh).resample(20.0).slice(0, 40)
    contacts = np.zeros((walk.frames, 4), np.float32)
    contacts[10:16, 0] = 1.0
    locked = sinc.foot_lock(walk, contacts)
    ankle = sinc.forward_kinematics(locked)[10:16, 7]
    # soft IK (FootLockParams::soft_reach) eases the last 4 % of the leg's reach: this walk's
    # stance leg is at 97.5-99 % of it, so the pin holds to a few mm (measured 2.6 mm; the
    # free ankle moves 1.2 mm in this stance, a gliding one centimetres a frame)
    assert np.abs(ankle - ankle.mean(axis=0)).max() < 5e-3
    with pytest.raises(sinc.SincError, match="contacts"):
        sinc.foot_lock(walk, np.zeros((3, 4), np.float32))


def test_gait_rejects_a_one_frame_motion():
    with pytest.raises(sinc.SincError, match="frames"):
        sinc.gait_figures(sinc.Motion(np.zeros((1, 22, 3)), np.zeros((1, 3)), 20.0))


def test_generate_foot_lock_switch(model):
    raw = sinc.generate("walk forward", seconds=3, seed=2, foot_lock=False)[0]
    locked = sinc.generate("walk forward", seconds=3, seed=2)[0]  # on by default
    again = sinc.generate("walk forward", seconds=3, seed=2)[0]
    np.testing.assert_array_equal(locked.poses, again.poses)
    # only the legs may change: pelvis path and upper body are the model's
    np.testing.assert_array_equal(raw.trans, locked.trans)
    legs = [1, 2, 4, 5, 7, 8]
    others = [j for j in range(22) if j not in legs]
    np.testing.assert_array_equal(raw.poses[:, others], locked.poses[:, others])
    g = sinc.gait_figures(locked)
    assert math.isnan(g["stance_slip"]) or g["stance_slip"] >= 0.0


def test_dataset_clips_filters(tmp_path):
    with pytest.raises(sinc.SincError):
        sinc.dataset_clips(str(tmp_path / "missing.bin"))


def test_looped_gait_extends_a_real_walk_without_a_pop(walk_bvh):
    take = sinc.load_bvh(walk_bvh).resample(20.0)
    walk = take.slice(0, 60)
    looped, a, b, seam = sinc.looped_gait(walk, 8.0)
    assert looped.frames >= 160 and 0 <= a < b < walk.frames and b - a >= 12
    assert seam < 0.08, seam
    joints, src = sinc.forward_kinematics(looped), sinc.forward_kinematics(walk)
    np.testing.assert_allclose(joints[:b], src[:b], atol=1e-9)  # it starts as the take
    step = lambda j: np.linalg.norm(np.diff(j, axis=0), axis=2).max()
    assert step(joints) < 1.2 * step(src)  # the seams jump no more than the take moves
    g, g_src, g_take = sinc.gait_figures(looped), sinc.gait_figures(walk), sinc.gait_figures(take)
    assert abs(g["cadence"] - g_take["cadence"]) < 0.3  # (3 s of it count too few steps to compare)
    assert abs(g["thigh_swing_deg"] - g_src["thigh_swing_deg"]) < 2.0
    assert g["travel_along_facing_m"] > 2.0 * g_src["travel_along_facing_m"]
    with pytest.raises(sinc.SincError, match="fewer than two cycles"):
        sinc.looped_gait(walk.slice(0, 20), 8.0)


def _hdm05_data(tmp_path) -> str:
    """The data cache, or on a fresh checkout (CI) HDM05 alone, built from the real archive."""
    data = os.path.join(os.environ.get("SINC_DATA_CACHE", "build/data-cache"), "dataset-20fps.bin")
    if not os.path.exists(data):
        from sinc import cli
        data = str(tmp_path / "hdm05-20fps.bin")
        assert cli.main(["data", "build", "--datasets", "hdm05", "--out", data, "--quiet"]) == 0
    return data


def _largest_heading_offset_deg(motion):
    """The most the hips' facing strays from the first frame's, degrees."""
    j = motion.joints(22)
    left, right = sinc.JOINT_NAMES.index("left_hip"), sinc.JOINT_NAMES.index("right_hip")
    across = j[:, left, :2] - j[:, right, :2]
    angle = np.unwrap(np.arctan2(across[:, 1], across[:, 0]))
    return float(np.degrees(np.abs(angle - angle[0]).max()))


def test_straightened_real_jogs_go_straight_and_keep_their_gait(tmp_path):
    """The data's only jogs (HDM05) circle left; --straight-jogs trains on them straightened."""
    clips = sinc.dataset_clips(_hdm05_data(tmp_path), split="train", contents=["jogLeftCircle4StepsRstart"])
    assert clips, "the dataset should hold HDM05's jogs"
    for c in clips[:4]:
        straight = sinc.straightened(c["motion"])
        before, after = sinc.gait_figures(c["motion"]), sinc.gait_figures(straight)
        assert abs(before["turn_deg"]) > 45.0, before
        assert abs(after["turn_deg"]) < 10.0, after  # first to last frame: the pelvis' sway in a step
        assert abs(after["thigh_swing_deg"] - before["thigh_swing_deg"]) < 1.5, (before, after)
        assert after["stance_slip"] < before["stance_slip"] + 0.08, (before, after)
        # Straight all along, as training sees it (looped to 6 s): they start almost straight and
        # turn hard at the end, and a constant counter-turn left them 30-60 degrees off for most
        # of the clip.
        looped = sinc.straightened(sinc.looped_gait(straight, 6.0)[0])
        for m in (straight, looped):
            assert _largest_heading_offset_deg(m) < 20.0, c["id"]


def test_mirrored_real_kicks_kick_with_the_other_leg_and_jogs_circle_the_other_way(tmp_path):
    """--mirror trains on every clip done with the other side: HDM05's left front kicks become
    right ones as high, its left-circling jogs circle right, and "left" in a sentence is "right"."""
    data = _hdm05_data(tmp_path)
    left, right = sinc.JOINT_NAMES.index("left_ankle"), sinc.JOINT_NAMES.index("right_ankle")
    for c in sinc.dataset_clips(data, split="train", contents=["kickLFront1Reps"])[:4]:
        j, k = c["motion"].joints(22), sinc.mirrored(c["motion"]).joints(22)
        lift = lambda p, a: float(p[:, a, 2].max() - p[:, a, 2].min())
        assert lift(j, left) > 0.5 and lift(j, right) < 0.25, c["id"]  # the real clip kicks with the left
        assert abs(lift(k, right) - lift(j, left)) < 0.03 and abs(lift(k, left) - lift(j, right)) < 0.03
    for c in sinc.dataset_clips(data, split="train", contents=["jogLeftCircle4StepsRstart"])[:2]:
        before, after = sinc.gait_figures(c["motion"]), sinc.gait_figures(sinc.mirrored(c["motion"]))
        assert before["turn_deg"] > 45.0 and abs(after["turn_deg"] + before["turn_deg"]) < 5.0, (before, after)
        assert abs(after["thigh_swing_deg"] - before["thigh_swing_deg"]) < 1.0
    assert sinc.mirrored_text("kick forward with the Left leg") == "kick forward with the Right leg"


def test_amplitude_scaled_real_throws_swing_wider_and_keep_their_feet_on_the_floor(tmp_path):
    """--amplitude trains on views whose body groups swing wider or narrower away from their first
    pose: HDM05's real throws scaled 1.3x throw faster (+7-21 %; the root's turn, which is kept,
    carries part of the wrist's speed), scaled 0.7x slower (-16-25 %), and the lowest joint of every
    frame stays at its height (the feet stay on the floor)."""
    from sinc import coverage
    data = _hdm05_data(tmp_path)
    clips = sinc.dataset_clips(data, split="train", contents=["throwBasketball"])[:3]
    assert clips
    peak = lambda m: coverage.wrist_peak_speed(coverage.positions(m), m.fps)
    for c in clips:
        m = c["motion"]
        wide, narrow = sinc.amplitude_scaled(m, [1.3] * 4), sinc.amplitude_scaled(m, [0.7] * 4)
        assert peak(wide) > 1.05 * peak(m) and peak(narrow) < 0.88 * peak(m), (c["id"], peak(narrow), peak(m), peak(wide))
        for scaled in (wide, narrow, sinc.amplitude_scaled(m, [1.3, 0.8, 1.2, 0.9])):
            j, k = m.joints(22), scaled.joints(22)
            np.testing.assert_allclose(k[:, :, 2].min(axis=1), j[:, :, 2].min(axis=1), atol=1e-6)
            np.testing.assert_allclose(scaled.trans[:, :2], m.trans[:, :2], atol=1e-9)
    with pytest.raises(sinc.SincError, match="scale"):
        sinc.amplitude_scaled(clips[0]["motion"], [1, 1, 0, 1])


def test_delayed_start_real_throws_peak_later_by_the_hold(tmp_path):
    """--delay-start trains on views that hold the first pose before the action: a real throw held
    1 s has its fastest wrist frame 20 frames (at 20 fps) later, the same speed, and the held
    frames are the first pose and root; a negative hold is refused by name."""
    from sinc import coverage
    data = _hdm05_data(tmp_path)
    clips = sinc.dataset_clips(data, split="train", contents=["throwBasketball"])[:3]
    assert clips
    for c in clips:
        m = c["motion"]
        hold = int(round(m.fps))
        late = sinc.delayed_start(m, hold)
        assert late.frames == m.frames + hold
        np.testing.assert_array_equal(late.poses[:hold + 1], np.repeat(m.poses[:1], hold + 1, axis=0))
        np.testing.assert_array_equal(late.trans[hold:], m.trans)
        wrists = [coverage.L_WRIST, coverage.R_WRIST]
        speed = lambda x: np.linalg.norm(np.diff(coverage.positions(x)[:, wrists], axis=0), axis=-1).max(axis=1)
        assert int(np.argmax(speed(late))) == int(np.argmax(speed(m))) + hold, c["id"]
        assert abs(coverage.wrist_peak_speed(coverage.positions(late), late.fps)
                   - coverage.wrist_peak_speed(coverage.positions(m), m.fps)) < 1e-6
    with pytest.raises(sinc.SincError, match="delay"):
        sinc.delayed_start(clips[0]["motion"], -1)


def _windows(m, seconds=2.5):
    n = int(round(seconds * m.fps))
    return [m.slice(k, k + n) for k in range(0, m.frames - n + 1, n)]


def test_a_12_second_walk_steps_in_every_window(model):
    """Past the model's 5 s training crops one decode of the whole clip stopped stepping (cadence
    0.4, swing 2.5 deg from 5 s on); long clips are now made in 5 s windows (sinc.generate's long
    path): every 2.5 s window steps like the 5 s clips (samples averaged, foot lock off)."""
    motions = sinc.generate("walk forward", seconds=12, samples=8, seed=0, model=model, foot_lock=False)
    assert all(m.frames == 240 for m in motions)
    for w in range(len(_windows(motions[0]))):
        figures = [sinc.gait_figures(_windows(m)[w]) for m in motions]
        cadence = np.mean([f["cadence"] for f in figures])
        swing = np.mean([f["thigh_swing_deg"] for f in figures])
        assert 1.4 <= cadence <= 2.4 and swing >= 10.0, (w, cadence, swing)
    assert np.abs(motions[0].poses - motions[1].poses).max() > 1e-3, "the samples are all alike"
    again = sinc.generate("walk forward", seconds=12, samples=8, seed=0, model=model, foot_lock=False)
    np.testing.assert_array_equal(motions[2].poses, again[2].poses)


def test_a_long_walk_keeps_waving_in_every_window(model):
    from sinc import coverage
    for method in ("sinc", "compose"):
        m = sinc.generate(["walk forward", "wave with the right hand"], seconds=12, seed=1, model=model,
                          method=method)[0]
        for w, part in enumerate(_windows(m)):
            assert coverage.right_hand_up(coverage.positions(part), m.fps) > 0.15, (method, w)
            assert sinc.gait_figures(part)["cadence"] > 1.0, (method, w)
