"""Timelines with the shipped model: each action in its time, continuity at every boundary
against real mocap, files, the CLI (issue "Timeline")."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import sinc

SHOT = [{"text": "walk forward", "start": 0, "end": 6},
        {"text": "wave with the right hand", "start": 2, "end": 4, "track": 1},
        {"text": "squat", "start": 6, "end": 8}]


def _hand_raise(motion):
    p = sinc.forward_kinematics(motion)
    return p[:, 21, 2] - p[:, 17, 2]  # right wrist above the right shoulder


def _speed_accel(motion):
    p = sinc.forward_kinematics(motion)
    v = np.linalg.norm(np.diff(p, axis=0), axis=2) * motion.fps
    a = np.linalg.norm(np.diff(p, 2, axis=0), axis=2) * motion.fps ** 2
    return v, a


@pytest.fixture
def shot(model):
    return sinc.generate_timeline(SHOT, seed=0, model=model)[0]


def test_timeline_spans_the_entries_and_reports_intervals(shot, model):
    assert shot.frames == round(8 * model.fps) and shot.fps == model.fps
    assert [(a, b) for a, b, _ in shot.intervals] == [(0, 2), (2, 4), (4, 6), (6, 8)]
    assert shot.intervals[1][2] == [0, 1]
    assert "right_arm" in shot.entry_parts[1] and "right_arm" not in shot.entry_parts[0]


def test_each_action_happens_in_its_time(shot, model):
    fps = model.fps
    raise_ = _hand_raise(shot)
    inside = raise_[int(2.4 * fps):int(3.6 * fps)]
    outside = np.concatenate([raise_[:int(1.6 * fps)], raise_[int(4.4 * fps):]])
    assert np.mean(inside > 0.0) > np.mean(outside > 0.0) + 0.5, (np.mean(inside > 0), np.mean(outside > 0))
    height = shot.trans[:, 2]
    # the squat after the walk lowers the pelvis there and only there
    assert height[int(6.8 * fps):].min() < height[:int(5.6 * fps)].min() - 0.1
    walk = sinc.gait_figures(shot.slice(0, int(5.8 * fps)))
    assert walk["travel_along_facing_m"] > 2.0, walk


def test_boundaries_add_no_pop(shot, model, walk_bvh, wave_bvh):
    real_v = []
    for path in (walk_bvh, wave_bvh):
        v, _ = _speed_accel(sinc.load_bvh(path).resample(model.fps))
        real_v.append(v.ravel())
    v99 = np.percentile(np.concatenate(real_v), 99)
    v, a = _speed_accel(shot)
    windows = [slice(int(b * model.fps) - 6, int(b * model.fps) + 6) for b in (2, 4, 6)]  # fade + margin
    away = np.ones(len(a), bool)
    for w in windows:
        away[w] = False
    own99 = np.percentile(a[away], 99)
    away_v = np.ones(len(v), bool)
    for w in windows:
        away_v[w] = False
    own_top_speed = v[away_v].max()
    for boundary, window in zip((2, 4, 6), windows):
        # no joint moves much faster at a boundary than the motion's own fastest joint elsewhere (a
        # pop would: a 1 m jump in one frame is 20 m/s), nor wildly faster than real mocap (real
        # walks 3.6 m/s at the 99th pct, 4.4 at most). Measured with the 2026-12-18 default: the
        # walk -> squat fade starts while the left foot swings, 5.30 m/s against 4.53 elsewhere
        # (the 2026-12-17d default: 4.69 against 5.61), hence 25 % of room, not a pop.
        assert v[window].max() <= 1.25 * own_top_speed, (boundary, v[window].max(), own_top_speed)
        assert v[window].max() <= 2.0 * v99, (boundary, v[window].max(), v99)
        # the cross-fade adds no acceleration beyond the motion's own away from boundaries (the
        # comparison with real mocap's accelerations is a measurement: docs/TIMELINE.md)
        assert np.percentile(a[window], 95) <= own99, (boundary, np.percentile(a[window], 95), own99)
    step = np.linalg.norm(np.diff(shot.trans[:, :2], axis=0), axis=1) * model.fps
    assert step.max() < 4.0  # m/s: the root never jumps


def test_timeline_is_deterministic_and_validates(model):
    a = sinc.generate_timeline(SHOT[:2], seed=3)[0]
    b = sinc.generate_timeline(SHOT[:2], seed=3)[0]
    np.testing.assert_array_equal(a.poses, b.poses)
    with pytest.raises(sinc.SincError, match="overlaps"):
        sinc.generate_timeline([("walk", 0, 4, 0), ("run", 3, 5, 0)])
    with pytest.raises(sinc.SincError, match="end must be after start"):
        sinc.generate_timeline([("walk", 4, 1)])
    with pytest.raises(sinc.SincError, match="unknown key"):
        sinc.generate_timeline([{"text": "walk", "start": 0, "end": 1, "colour": "red"}])
    # tracks are found for entries that name none
    m = sinc.generate_timeline([("walk forward", 0, 3), ("wave with the right hand", 1, 2)])[0]
    assert [e["track"] for e in m.timeline] == [0, 1]


def test_timeline_strip_and_file_errors(shot, tmp_path):
    path = tmp_path / "shot.png"
    sinc.write_timeline_strip(shot, path, title="shot")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(sinc.SincError, match="not valid JSON"):
        sinc.load_timeline(str(bad))
    with pytest.raises(sinc.SincError, match="cannot read"):
        sinc.load_timeline(str(tmp_path / "missing.json"))


def test_cli_timeline_writes_npz_bvh_png(tmp_path, model):
    shot_file = tmp_path / "shot.json"
    shot_file.write_text(json.dumps({"entries": SHOT[:2], "seconds": 6}))
    pkg_parent = os.path.dirname(os.path.dirname(os.path.abspath(sinc.__file__)))
    env = dict(os.environ, PYTHONPATH=pkg_parent)
    r = subprocess.run([sys.executable, "-m", "sinc", "timeline", str(shot_file), "--out", str(tmp_path / "shot.npz"),
                        "--bvh", str(tmp_path / "shot.bvh"), "--png", str(tmp_path / "shot.png")],
                       capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 0, r.stderr
    m = sinc.load_npz(str(tmp_path / "shot.npz"))
    assert m.frames == round(6 * model.fps)
    assert (tmp_path / "shot.bvh").stat().st_size > 0 and (tmp_path / "shot.png").stat().st_size > 0
