"""Retargeting from Python (sinc.retarget_to_rig / skeleton_rig, issue "Blender where users are"):
a real mocap skeleton as the target rig, the optional quality report, bad files."""
import numpy as np
import pytest

import sinc


def test_a_motion_onto_a_real_bvh_skeleton(walk_bvh):
    walk = sinc.load_bvh(walk_bvh).resample(20)
    rig = sinc.skeleton_rig(walk_bvh)
    result = sinc.retarget_to_rig(walk, rig)
    assert result["map"] == "bandai-namco"
    T, B = walk.frames, len(rig["names"])
    assert result["quaternions"].shape == (T, B, 4)
    assert np.allclose(np.linalg.norm(result["quaternions"], axis=2), 1.0, atol=1e-6)
    q = result["quality"]
    # the walk onto its own skeleton: the limbs point where they pointed (the leg fit moves the
    # thighs and shins a little); the torso keeps the skeleton's carriage (its frame 0, the rig's rest)
    assert q["bones_compared"] >= 12 and q["limb_mean_angle_deg"] < 0.5 and q["mean_angle_deg"] < 3.0, q
    # quality=False skips the per-frame comparison and leaves the channels as they were
    fast = sinc.retarget_to_rig(walk, rig, quality=False)
    assert fast["quality"] is None
    assert np.array_equal(fast["quaternions"], result["quaternions"])
    assert np.array_equal(fast["root_location"], result["root_location"])


def test_skeleton_rig_names_a_file_it_cannot_read(tmp_path):
    txt = tmp_path / "take.txt"
    txt.write_text("not a skeleton")
    with pytest.raises(sinc.SincError, match="take.txt.*expected .bvh, .asf or .amc"):
        sinc.skeleton_rig(txt)
    upper = tmp_path / "TAKE.BVH"
    upper.write_bytes(b"HIERARCHY\nROOT")
    with pytest.raises(sinc.SincError, match="TAKE.BVH"):  # read as BVH (case-insensitive), truncated
        sinc.skeleton_rig(upper)
