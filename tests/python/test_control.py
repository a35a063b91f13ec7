"""Paths and waypoints through the Python API (sinc.generate(..., path=/waypoints=), root warping):
a walk along the committed path set stays within 5 cm of each path on average and 15 cm at most,
ends at its end and still steps; waypoints are met at their times; an infeasible speed is cut with
a warning; bad paths are clear errors, checked before the model runs."""
import json
import os

import numpy as np
import pytest

import sinc

PATHS = json.load(open(os.path.join(os.path.dirname(__file__), "..", "data", "control-paths.json")))["paths"]


@pytest.mark.parametrize("name", ["S-curve 6 m, 1 m sway", "circle radius 1.5 m", "figure 8, 1.2 m loops",
                                  "sharp corner 90 deg"])
def test_a_walk_follows_the_path_and_still_steps(model, name):
    path = np.array(PATHS[name])
    length = np.linalg.norm(np.diff(path, axis=0), axis=1).sum()
    m = sinc.generate(["walk forward", "wave with the right hand"], seconds=length / 0.9, seed=1, model=model,
                      path=path)[0]
    fit = sinc.path_fit(m, path)
    assert fit["mean_m"] < 0.05 and fit["max_m"] < 0.15 and fit["end_m"] < 0.01, fit
    g = sinc.gait_figures(m)
    assert g["thigh_swing_deg"] >= 10 and 1.5 <= g["cadence"] <= 2.3, g
    assert g["stance_slip"] < 0.05, g  # foot lock after the warp


def test_waypoints_are_met_at_their_times(model):
    w = [{"time": 0.0, "position": [0, 0]}, {"time": 3.0, "position": [2, 1]}, {"time": 6.0, "position": [4, 0]}]
    m = sinc.generate(["walk forward"], seconds=6.0, model=model, waypoints=w)[0]
    for p in w:
        f = min(int(round(p["time"] * m.fps)), m.frames - 1)
        assert np.linalg.norm(m.trans[f, :2] - np.array(p["position"])) < 0.10, p


def test_a_path_too_long_for_the_action_is_cut_with_a_warning(model):
    with pytest.warns(sinc.SincWarning, match="times the .* covers; followed for"):
        m = sinc.generate(["walk forward"], seconds=2.0, model=model, path=[[0, 0], [20, 0]])[0]
    assert 0.5 < m.trans[-1, 0] < 5.0  # the closest feasible: as far as 1.5x its own walk


@pytest.mark.parametrize("path, message", [([[0, 0]], "at least 2 points"), ([[0, 0], [float("nan"), 1]], "finite"),
                                           ([[0, 0], [0, 0]], "repeats"), ("north", "list of \\[x, y\\]"),
                                           ([[0, 0, 0], [1, 0, 0]], "shape")])
def test_bad_paths_are_clear_errors(model, path, message):
    with pytest.raises(sinc.SincError, match=message):
        sinc.generate(["walk forward"], seconds=2.0, model=model, path=path)


def test_bad_waypoints_are_clear_errors(model):
    with pytest.raises(sinc.SincError, match="outside the clip"):
        sinc.generate(["walk forward"], seconds=2.0, model=model, waypoints=[{"time": 5.0, "position": [1, 0]}])
    with pytest.raises(sinc.SincError, match="needs \"time\" and \"position\""):
        sinc.generate(["walk forward"], seconds=2.0, model=model, waypoints=[{"t": 1}])
    with pytest.raises(sinc.SincError, match="give one of them"):
        sinc.generate(["walk forward"], seconds=2.0, model=model, path=[[0, 0], [1, 0]],
                      waypoints=[{"time": 1.0, "position": [1, 0]}])


def test_command_line_path_and_waypoints(tmp_path):
    import subprocess
    import sys
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    env = dict(os.environ, PYTHONPATH=os.path.join(root, "python"))
    out = tmp_path / "p.npz"
    run = lambda *a: subprocess.run([sys.executable, "-m", "sinc", "generate", "walk forward", "--seconds", "6", *a],
                                    capture_output=True, text=True, env=env, timeout=120)
    r = run("--path", "0,0 3,0 3,3", "--out", str(out))
    assert r.returncode == 0, r.stderr
    fit = sinc.path_fit(sinc.load(str(out)), [[0, 0], [3, 0], [3, 3]])
    assert fit["mean_m"] < 0.05 and fit["end_m"] < 0.01
    way = tmp_path / "w.json"
    way.write_text(json.dumps([{"time": 0, "position": [0, 0]}, {"time": 6, "position": [4, 2]}]))
    assert run("--waypoints", str(way), "--out", str(tmp_path / "w.npz")).returncode == 0
    target = '[{"joint": "left_wrist", "start": 1, "end": 2, "position": [0.5, -0.3, 1.4]}]'
    assert run("--path", "0,0 3,0", "--targets", target, "--out", str(tmp_path / "t.npz")).returncode == 0
    bad = run("--path", "0,0 x", "--out", str(tmp_path / "b.npz"))
    assert bad.returncode == 1 and "--path: expected" in bad.stderr


def test_a_hand_is_held_at_a_point_and_unreachable_points_warn(model):
    still = sinc.generate(["stand still"], seconds=4.0, model=model)[0]
    shoulder = still.joints(22)[40, 17]
    goal = (shoulder + [0.0, -0.45, 0.25]).tolist()
    m = sinc.generate(["stand still"], seconds=4.0, model=model,
                      targets=[{"joint": "right_wrist", "start": 1.0, "end": 3.0, "position": goal}])[0]
    held = m.joints(22)[20:61, 21]
    assert np.linalg.norm(held - goal, axis=1).max() < 0.03
    acc = np.linalg.norm(np.diff(m.joints(22), 2, axis=0), axis=-1) * m.fps ** 2
    assert acc.max() < 116.9  # blended in and out, no pop
    with pytest.warns(sinc.SincWarning, match="right_wrist misses"):
        sinc.hold_targets(still, [{"joint": "right_wrist", "start": 1.0, "end": 2.0, "position": [0, -3, 1]}])
    with pytest.raises(sinc.SincError, match="unknown joint 'nose'"):
        sinc.hold_targets(still, [{"joint": "nose", "start": 1.0, "end": 2.0, "position": [0, 0, 1]}])
    with pytest.raises(sinc.SincError, match="cannot be held"):
        sinc.hold_targets(still, [{"joint": "head", "start": 1.0, "end": 2.0, "position": [0, 0, 1]}])


def test_a_key_pose_is_taken_at_its_time(model):
    walk = sinc.generate(["walk forward"], seconds=5.0, model=model)[0]
    squat = sinc.generate(["do a squat"], seconds=5.0, model=model)[0]
    key = squat.joints(22)[50]
    m = sinc.generate(["walk forward"], seconds=5.0, model=model, keys=[{"time": 2.5, "joints": key.tolist()}])[0]
    j = m.joints(22)
    assert np.abs((j[50] - j[50, 0]) - (key - key[0])).max() < 0.03
    assert m.key_error[0] < 0.03
    acc = np.linalg.norm(np.diff(j, 2, axis=0), axis=-1) * m.fps ** 2
    assert acc.max() < 116.9
    np.testing.assert_allclose(j[:30], walk.joints(22)[:30])  # away from the key: the walk
    with pytest.raises(sinc.SincError, match="needs \\(22, 3\\)"):
        sinc.hold_key_poses(walk, [{"time": 1.0, "joints": key[:20].tolist()}])
