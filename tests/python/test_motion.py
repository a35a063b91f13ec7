"""sinc.Motion: construction, shape checks, copies, pickling, kinematics."""
import pickle

import numpy as np
import pytest

import sinc


def test_motion_from_arrays_round_trips_values():
    rng = np.random.default_rng(0)
    poses = rng.normal(scale=0.3, size=(12, 22, 3))
    trans = rng.normal(size=(12, 3))
    m = sinc.Motion(poses, trans, fps=30)
    assert (m.frames, m.num_joints, m.fps) == (12, 22, 30)
    np.testing.assert_array_equal(m.poses, poses)
    np.testing.assert_array_equal(m.trans, trans)
    assert m.seconds == pytest.approx(0.4)
    assert len(m) == 12


def test_flat_amass_poses_and_float32_are_accepted():
    poses = np.zeros((5, 66), dtype=np.float32)
    m = sinc.Motion(poses, np.zeros((5, 3), dtype=np.float32), 20)
    assert m.poses.shape == (5, 22, 3) and m.poses.dtype == np.float64


def test_non_contiguous_input_is_copied_correctly():
    base = np.arange(10 * 22 * 3 * 2, dtype=np.float64).reshape(10, 22, 6) * 1e-3
    poses = base[:, :, ::2]  # strided view
    m = sinc.Motion(poses, np.zeros((10, 3)), 20)
    np.testing.assert_array_equal(m.poses, poses)


@pytest.mark.parametrize("poses, trans, message", [
    (np.zeros((4, 21, 3)), np.zeros((4, 3)), "poses"),
    (np.zeros((4, 22, 3)), np.zeros((5, 3)), "trans"),
    (np.zeros((4, 22, 3)), np.zeros((4, 2)), "trans"),
    ("not an array", np.zeros((4, 3)), "poses"),
    (np.zeros((0, 22, 3)), np.zeros((0, 3)), "frame"),
])
def test_bad_shapes_raise_sinc_error_naming_the_argument(poses, trans, message):
    with pytest.raises(sinc.SincError, match=message):
        sinc.Motion(poses, trans, 20)


def test_non_finite_values_and_bad_fps_are_rejected():
    poses = np.zeros((3, 22, 3))
    poses[1, 4, 2] = np.nan
    with pytest.raises(sinc.SincError):
        sinc.Motion(poses, np.zeros((3, 3)), 20)
    with pytest.raises(sinc.SincError, match="fps"):
        sinc.Motion(np.zeros((3, 22, 3)), np.zeros((3, 3)), 0)


def test_sinc_error_is_a_value_error():
    assert issubclass(sinc.SincError, ValueError)


def test_arrays_are_copies_and_assignment_checks_length():
    m = sinc.Motion.rest(6, fps=20)
    p = m.poses
    p[:] = 1.0
    assert np.all(m.poses == 0)  # reading gave a copy
    m.poses = p * 0.1
    np.testing.assert_allclose(m.poses, 0.1)
    with pytest.raises(sinc.SincError, match="frames"):
        m.trans = np.zeros((7, 3))
    np.testing.assert_array_equal(m.trans, np.zeros((6, 3)))  # unchanged after the failed assignment


def test_pickle_and_copy_keep_the_data():
    m = sinc.Motion(np.full((4, 24, 3), 0.2), np.ones((4, 3)), 25)
    for other in (pickle.loads(pickle.dumps(m)), m.copy()):
        np.testing.assert_array_equal(other.poses, m.poses)
        np.testing.assert_array_equal(other.trans, m.trans)
        assert other.fps == 25 and other.num_joints == 24


def test_rest_pose_joints_are_the_rest_skeleton_turned_z_up():
    # AMASS convention: the global orientation carries Y-up -> Z-up; identity would lie down.
    m = sinc.Motion.rest(1, joints=22)
    joints = m.joints()
    rest = sinc.rest_positions()[:22]
    np.testing.assert_allclose(joints[0], rest, atol=1e-12)
    stood = sinc.Motion(np.tile([np.pi / 2, 0, 0], (1, 22, 1)) * (np.arange(22) == 0)[None, :, None],
                        np.zeros((1, 3)), 20)
    j = stood.joints()[0]
    np.testing.assert_allclose(j[:, 2], rest[:, 1], atol=1e-9)  # Y up became Z up
    np.testing.assert_allclose(j[:, 1], -rest[:, 2], atol=1e-9)


def test_joints_with_hands_and_translation():
    m = sinc.Motion(np.zeros((2, 22, 3)), np.array([[0, 0, 0], [1, 2, 3]], float), 20)
    j = m.joints(24)
    assert j.shape == (2, 24, 3)
    np.testing.assert_allclose(j[1] - j[0], np.tile([1, 2, 3], (24, 1)), atol=1e-12)
    with pytest.raises(sinc.SincError, match="22 or 24"):
        m.joints(23)


def test_slice_resample_and_with_joints():
    m = sinc.Motion(np.zeros((30, 22, 3)), np.linspace([0, 0, 0], [2.9, 0, 0], 30), 30)
    s = m.slice(10, 20)
    assert s.frames == 10 and s.trans[0, 0] == pytest.approx(1.0)
    r = m.resample(10)
    assert r.fps == 10 and r.frames == 10
    np.testing.assert_allclose(r.trans[-1, 0], 2.7, atol=1e-9)
    assert m.with_joints(24).num_joints == 24
    with pytest.raises(sinc.SincError):
        m.slice(5, 5)


def test_armature_channels_are_sign_continuous_unit_quaternions():
    rng = np.random.default_rng(1)
    poses = np.cumsum(rng.normal(scale=0.4, size=(50, 22, 3)), axis=0)
    m = sinc.Motion(poses, np.zeros((50, 3)), 20)
    q, loc = sinc.armature_channels(m)
    assert q.shape == (50, 24, 4) and loc.shape == (50, 3)
    np.testing.assert_allclose(np.linalg.norm(q, axis=2), 1.0, atol=1e-6)
    assert (np.einsum("tbi,tbi->tb", q[1:].astype(float), q[:-1].astype(float)) >= 0).all()
    back = sinc.motion_from_armature_channels(q, loc, 20, joints=22)
    np.testing.assert_allclose(back.joints(), m.joints(), atol=1e-5)


def test_mannequin_mesh_is_consistent():
    mesh = sinc.mannequin_mesh()
    n = len(mesh["vertices"])
    assert mesh["faces"].max() < n and mesh["faces"].min() >= 0
    assert set(np.unique(mesh["vertex_bone"])) <= set(range(24))
    assert set(np.unique(mesh["face_part"])) == set(range(6))
