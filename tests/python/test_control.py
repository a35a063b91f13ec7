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
        sinc.hold_targets(still, [{"joint": "left_knee", "start": 1.0, "end": 2.0, "position": [0, 0, 1]}])


def test_a_key_pose_is_taken_at_its_time(model):
    walk = sinc.generate(["walk forward"], seconds=5.0, model=model)[0]
    squat = sinc.generate(["do a squat"], seconds=5.0, model=model)[0]
    key = squat.joints(22)[50]
    keys = [{"time": 2.5, "joints": key.tolist()}]
    for method in ("latent", "blend"):
        m = sinc.generate(["walk forward"], seconds=5.0, model=model, keys=keys, key_method=method)[0]
        j = m.joints(22)
        assert np.abs((j[50] - j[50, 0]) - (key - key[0])).max() < 0.03, method
        assert m.key_error[0] < 0.03, method
        acc = np.linalg.norm(np.diff(j, 2, axis=0), axis=-1) * m.fps ** 2
        assert acc.max() < 116.9, method
        if method == "blend":
            np.testing.assert_allclose(j[:30], walk.joints(22)[:30])  # away from the key: the walk itself
        else:  # the fitted sample is another walk, still walking
            assert np.linalg.norm(j[-1, 0, :2] - j[0, 0, :2]) > 1.0
    # The same request twice: the same motion (the fit is deterministic).
    a = sinc.generate(["walk forward"], seconds=3.0, model=model, keys=keys[:0] + [{"time": 1.0, "joints": key.tolist()}])
    b = sinc.generate(["walk forward"], seconds=3.0, model=model, keys=[{"time": 1.0, "joints": key.tolist()}])
    np.testing.assert_array_equal(a[0].joints(22), b[0].joints(22))
    with pytest.raises(sinc.SincError, match="key_method"):
        sinc.generate(["walk forward"], seconds=3.0, model=model, keys=keys[:0] + [{"time": 1.0, "joints": key.tolist()}],
                      key_method="magic")
    with pytest.raises(sinc.SincError, match="outside the clip"):
        sinc.generate(["walk forward"], seconds=3.0, model=model, keys=[{"time": 4.0, "joints": key.tolist()}])
    with pytest.raises(sinc.SincError, match="needs \\(22, 3\\)"):
        sinc.hold_key_poses(walk, [{"time": 1.0, "joints": key[:20].tolist()}])


def test_latent_key_fit_moves_the_sample_onto_world_keys(model):
    # Keys from a real-looking walk of the model itself, 1.5 s apart, placed elsewhere in the world.
    source = sinc.generate(["walk forward"], seconds=5.0, model=model, seed=3)[0]
    shift = np.array([2.0, -1.0, 0.0])
    J = source.joints(22) + shift
    keys = [{"time": 0.0, "joints": J[20].tolist(), "world": True},
            {"time": 1.5, "joints": J[50].tolist(), "world": True}]
    frames = 31
    text = "walk forward"
    fitted = sinc.control.fit_key_poses(model, text, frames, keys, samples=2, seed=0)
    z0 = model.sample_latents(text, frames, 2, 0)
    for (motion, contacts), z in zip(fitted, z0):
        assert contacts.shape == (frames, 4)
        got = motion.joints(22)
        err = [np.linalg.norm(got[0] - J[20], axis=-1).mean(), np.linalg.norm(got[30] - J[50], axis=-1).mean()]
        assert max(err) < 0.08, err                       # the sample itself reaches both keys
        # the unfitted sample, placed on the first key the same way, misses by far more
        m0 = model.decode(z[None], frames)[0]
        yaw = sinc.control._facing(J[20]) - sinc.control._facing(m0.joints(22)[0])
        c, s = np.cos(yaw), np.sin(yaw)
        offset = J[20, 0] - np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]) @ m0.joints(22)[0, 0]
        offset[2] = 0
        plain = sinc.control.placed(m0, yaw, offset).joints(22)
        plain_err = [np.linalg.norm(plain[0] - J[20], axis=-1).mean(), np.linalg.norm(plain[30] - J[50], axis=-1).mean()]
        assert sum(plain_err) > 2 * sum(err), (plain_err, err)
    out = sinc.generate([text], seconds=frames / model.fps, model=model, keys=keys)[0]
    j = out.joints(22)
    assert np.linalg.norm(j[0] - J[20], axis=-1).max() < 0.03
    assert np.linalg.norm(j[30] - J[50], axis=-1).max() < 0.03


def test_a_timeline_entry_walks_its_path(model):
    path = [[0.0, 0.0], [2.5, 0.0], [2.5, 2.5]]
    shot = [{"text": "stand still", "start": 0, "end": 2},
            {"text": "walk forward", "start": 2, "end": 8, "path": path},
            {"text": "wave with the right hand", "start": 3, "end": 5, "track": 1},
            {"text": "stand still", "start": 8, "end": 10}]
    m = sinc.generate_timeline(shot, model=model)[0]
    span = m.slice(int(2 * m.fps), int(8 * m.fps) + 1)
    fit = sinc.path_fit(span, path)
    assert fit["mean_m"] < 0.05 and fit["max_m"] < 0.15 and fit["end_m"] < 0.05, fit
    j = m.joints(22)
    speed = np.linalg.norm(np.diff(j[:, 0, :2], axis=0), axis=-1) * m.fps
    assert speed.max() < 3.0  # no jump where the path's span begins or ends
    acc = np.linalg.norm(np.diff(j, 2, axis=0), axis=-1) * m.fps ** 2
    assert acc.max() < 116.9
    # standing after the path: where the path ended
    assert np.linalg.norm(j[-1, 0, :2] - path[-1]) < 0.4
    with pytest.raises(sinc.SincError, match="overlap in time"):
        sinc.generate_timeline([{"text": "walk forward", "start": 0, "end": 4, "path": path},
                                {"text": "jog forward", "start": 3, "end": 6, "track": 1, "path": path}], model=model)
    with pytest.raises(sinc.SincError, match="path"):
        sinc.generate_timeline([{"text": "walk forward", "start": 0, "end": 4, "path": [[0, 0]]}], model=model)


def test_the_head_is_held_through_the_spine(model):
    stand = sinc.generate(["stand still"], seconds=4.0, model=model)[0]
    j = stand.joints(22)
    head = sinc.JOINT_NAMES.index("head")
    point = j[20, head] + np.array([0.0, 0.0, -0.12])  # 12 cm lower: a nod of the whole upper body
    m = sinc.generate(["stand still"], seconds=4.0, model=model,
                      targets=[{"joint": "head", "start": 1.0, "end": 3.0, "position": point.tolist()}])[0]
    got = m.joints(22)
    assert np.linalg.norm(got[20:61, head] - point, axis=-1).max() < 0.03
    assert m.target_miss[0] < 0.03
    acc = np.linalg.norm(np.diff(got, 2, axis=0), axis=-1) * m.fps ** 2
    assert acc.max() < 116.9
    legs = [sinc.JOINT_NAMES.index(n) for n in ("left_ankle", "right_ankle", "left_knee", "right_knee")]
    np.testing.assert_allclose(got[:, legs], j[:, legs], atol=1e-9)  # only the spine bends
    with pytest.warns(sinc.SincWarning, match="head misses"):
        sinc.generate(["stand still"], seconds=4.0, model=model,
                      targets=[{"joint": "head", "start": 1.0, "end": 3.0, "position": (j[20, head] + [0, 0, -1.2]).tolist()}])


def test_a_waypoint_can_say_which_way_the_body_faces(model):
    w = [{"time": 0.0, "position": [0, 0]}, {"time": 3.0, "position": [2, 0], "facing": 90.0},
         {"time": 5.0, "position": [2, 0.5]}]
    m = sinc.generate(["walk forward"], seconds=5.0, model=model, waypoints=w)[0]
    plain = sinc.generate(["walk forward"], seconds=5.0, model=model, waypoints=[dict(p, facing=None) for p in w])[0]
    heading = np.degrees(sinc.facing_headings(m))
    at = int(3.0 * m.fps)
    assert abs((heading[at] - 90.0 + 180) % 360 - 180) < 3.0
    assert np.linalg.norm(m.trans[at, :2] - [2, 0]) < 0.10  # still at the waypoint
    # before the turn blends in, the same walk (foot lock may re-pin a step that overlaps it)
    np.testing.assert_allclose(m.joints(22)[:int(2.4 * m.fps)], plain.joints(22)[:int(2.4 * m.fps)], atol=0.02)
    with pytest.raises(sinc.SincError, match="facing must be a number"):
        sinc.generate(["walk forward"], seconds=5.0, model=model, waypoints=[dict(w[1], facing="north")])


def test_a_latent_fitted_to_a_whole_clip_lowers_the_trainings_reconstruction_loss(model):
    """sinc._native.fit_latent(motion=...): encoding by optimisation (scripts/latent-headroom.py)."""
    clip = sinc.generate(["walk forward", "wave with the right hand"], seconds=3.0, seed=2, model=model)[0]
    z0 = model.encode_motion([clip])[0]
    start = sinc._native.fit_latent(model, z0, clip.frames, motion=clip, iterations=0)["losses"]
    fit = sinc._native.fit_latent(model, z0, clip.frames, motion=clip, iterations=30, prior_weight=0.0)
    assert len(start) == 1 and fit["losses"][0] == pytest.approx(start[0], rel=1e-5)
    assert fit["losses"][-1] < 0.9 * start[0], fit["losses"]
    twice = sinc._native.fit_latent(model, z0, clip.frames, motion=clip, iterations=0, motion_weight=2.0)["losses"]
    assert twice[0] == pytest.approx(2 * start[0], rel=1e-5)
    with pytest.raises(sinc.SincError, match="the target motion has"):
        sinc._native.fit_latent(model, z0, clip.frames - 1, motion=clip, iterations=0)
