"""Motion files through the package: npz/BVH round trips, real mocap, clear errors."""
import numpy as np
import pytest

import sinc


def _motion():
    rng = np.random.default_rng(3)
    poses = rng.normal(scale=0.3, size=(20, 22, 3))
    trans = np.cumsum(rng.normal(scale=0.02, size=(20, 3)), axis=0) + [0, 0, 0.9]
    return sinc.Motion(poses, trans, 20)


def test_npz_round_trip_is_exact(tmp_path):
    m = _motion()
    m.save_npz(tmp_path / "m.npz")
    back = sinc.load_npz(tmp_path / "m.npz")
    np.testing.assert_allclose(back.poses, m.poses, atol=1e-12)
    np.testing.assert_allclose(back.trans, m.trans, atol=1e-12)
    assert back.fps == 20


def test_npz_is_readable_by_numpy(tmp_path):
    m = _motion()
    m.save_npz(str(tmp_path / "m.npz"))
    data = np.load(tmp_path / "m.npz")
    assert data["poses"].shape == (20, 66)
    assert float(data["mocap_framerate"]) == 20


def test_numpy_written_npz_loads(tmp_path):
    poses = np.zeros((7, 156))
    poses[:, 5] = 0.3
    np.savez_compressed(tmp_path / "amass.npz", poses=poses, trans=np.ones((7, 3)), mocap_framerate=60.0)
    m = sinc.load_npz(tmp_path / "amass.npz")
    assert (m.frames, m.num_joints, m.fps) == (7, 22, 60)
    assert m.poses[0, 1, 2] == pytest.approx(0.3)


def test_bvh_round_trip_keeps_joint_positions(tmp_path):
    m = _motion()
    m.save_bvh(tmp_path / "m.bvh")
    back = sinc.load_bvh(tmp_path / "m.bvh")
    np.testing.assert_allclose(back.joints(), m.joints(), atol=1e-5)


def test_real_bandai_take_is_retargeted(walk_bvh):
    m = sinc.load_bvh(walk_bvh, fps=20)
    assert m.fps == 20 and m.frames > 40
    j = m.joints()
    height = j[0, 15, 2] - j[0, [7, 8, 10, 11], 2].min()
    assert 1.3 < height < 1.8  # head above the feet: an upright, human-sized body in metres
    travelled = np.linalg.norm(m.trans[-1, :2] - m.trans[0, :2])
    assert travelled > 1.0  # a walk goes somewhere


def test_real_hdm05_take_loads(hdm05_amc):
    m = sinc.load_amc(hdm05_amc, fps=20)
    assert m.frames > 10 and m.fps == 20
    assert sinc.load(hdm05_amc).fps == 120


@pytest.mark.parametrize("text", ["", "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0\n", "garbage\n" * 5])
def test_corrupt_bvh_raises_sinc_error_with_the_file_name(tmp_path, text):
    p = tmp_path / "bad.bvh"
    p.write_text(text)
    with pytest.raises(sinc.SincError, match="bad.bvh"):
        sinc.load_bvh(p)


def test_truncated_npz_raises(tmp_path):
    _motion().save_npz(tmp_path / "m.npz")
    data = (tmp_path / "m.npz").read_bytes()
    (tmp_path / "cut.npz").write_bytes(data[: len(data) // 2])
    with pytest.raises(sinc.SincError, match="cut.npz"):
        sinc.load_npz(tmp_path / "cut.npz")


def test_missing_and_unknown_files(tmp_path):
    with pytest.raises(sinc.SincError, match="nope.bvh"):
        sinc.load_bvh(tmp_path / "nope.bvh")
    (tmp_path / "x.txt").write_text("hi")
    with pytest.raises(sinc.SincError):
        sinc.load(tmp_path / "x.txt")
