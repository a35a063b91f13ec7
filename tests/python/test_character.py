"""The shipped character through the Python API: the mannequin's arrays, a generated walk posed
on it (skinned vertices follow the bones, the sole stays on the floor, the stance foot is
planted as the SMPL motion's), gait figures of the rig's joints, and clear errors."""
import numpy as np
import pytest

import sinc


def test_mannequin_arrays():
    c = sinc.load_character()
    assert c["name"] == "Mannequin" and c["licence"] == "CC0 1.0"
    assert c["vertices"].shape == (8547, 3) and c["skin_bones"].shape == (8547, 4)
    np.testing.assert_allclose(c["skin_weights"].sum(1), 1.0, atol=1e-3)
    assert c["triangles"].max() < 8547
    assert c["vertices"][:, 2].max() - c["vertices"][:, 2].min() == pytest.approx(1.83, abs=0.01)
    assert len(c["names"]) == len(c["parents"]) == c["heads"].shape[0] == 53
    assert all(p < i for i, p in enumerate(c["parents"]))
    # the arrays are a rig retarget_to_rig takes as it is
    assert set(sinc.retarget.RIG_KEYS) <= set(c)


def test_walk_posed_on_the_mannequin():
    motion = sinc.generate(["walk forward"], seconds=3, seed=1)[0]
    p = sinc.pose_character(motion, vertices=True)
    T = motion.frames
    assert p["map"] == "rigify-game"
    assert p["heads"].shape == (T, 53, 3) and p["vertices"].shape == (T, 8547, 3)
    index = {n: i for i, n in enumerate(p["names"])}
    joints = p["heads"][:, [index[p["bones"][n]] for n in sinc.JOINT_NAMES[:22]]]
    rig_slip = sinc.gait_figures(joints, motion.fps)["stance_slip"]
    assert rig_slip <= sinc.gait_figures(motion)["stance_slip"] + 0.02
    low = p["vertices"][..., 2].min(axis=1)
    assert np.median(np.abs(low)) < 0.02  # the sole on the floor, not floating, not sunk
    # The body travels with the motion (scaled by the leg ratio).
    travel = np.linalg.norm(p["heads"][-1, p["root_bone"], :2] - p["heads"][0, p["root_bone"], :2])
    smpl_travel = np.linalg.norm(p["smpl_joints"][-1, 0, :2] - p["smpl_joints"][0, 0, :2])
    assert travel == pytest.approx(p["scale"] * smpl_travel, rel=0.1)
    assert p["quality"]["limb_mean_angle_deg"] < 2.0


def test_bad_character_files(tmp_path):
    with pytest.raises(sinc.SincError, match="cannot open"):
        sinc.load_character(tmp_path / "none.sincchar")
    bad = tmp_path / "bad.sincchar"
    bad.write_bytes(b"SINCCHR1" + b"\0" * 20)
    with pytest.raises(sinc.SincError, match="bad.sincchar"):
        sinc.load_character(bad)
    with pytest.raises(sinc.SincError, match="joints"):
        sinc.gait_figures(np.zeros((10, 21, 3)), 20.0)
