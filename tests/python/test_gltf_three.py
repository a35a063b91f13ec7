"""The glTF export read back by three.js's GLTFLoader (npm three, tests/js): the mannequin's
skinned mesh, its 53 bones and the animation arrive, and every bone's world position as three.js
plays the animation matches the core's retargeted pose within 1 mm at each tested frame."""
import json
import os
import shutil
import subprocess

import numpy as np
import pytest

import sinc

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
JS = os.path.join(ROOT, "tests", "js")


def _three(path, times):
    if shutil.which("node") is None:
        pytest.skip("no node on the PATH (scripts/install-deps.sh installs Node.js and three.js)")
    assert os.path.isdir(os.path.join(JS, "node_modules", "three")), \
        "three.js is not installed: npm ci --prefix tests/js (scripts/install-deps.sh does it)"
    out = subprocess.run(["node", os.path.join(JS, "gltf-joints.mjs"), str(path), ",".join(f"{t:.6f}" for t in times)],
                         check=True, capture_output=True, text=True, timeout=120)
    return json.loads(out.stdout)


@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
def test_three_js_reads_the_animated_mannequin(tmp_path, suffix):
    motion = sinc.generate(["walk forward", "wave with the right hand"], seconds=3.0)[0]
    path = tmp_path / f"walk{suffix}"
    sinc.write_gltf(motion, path)
    frames = [0, 17, 33, motion.frames - 1]
    got = _three(path, [k / motion.fps for k in frames])
    assert got["vertices"] == 8547 and got["primitives"] == 2
    assert len(got["bones"]) == 53
    assert got["animations"][0]["name"] == "SINC"
    assert got["animations"][0]["duration"] == pytest.approx((motion.frames - 1) / motion.fps, abs=1e-4)
    pose = sinc.pose_character(motion)
    # three.js sanitises node names ("DEF-thigh.L" -> "DEF-thighL"): compare by position in the skin.
    expected = pose["heads"][frames]                                  # (4, 53, 3), Z up
    expected_y_up = np.stack([expected[..., 0], expected[..., 2], -expected[..., 1]], axis=-1)
    np.testing.assert_allclose(np.array(got["frames"]), expected_y_up, atol=1e-3)
    # the body moves: the hips travel, the right hand rises
    assert np.linalg.norm(np.array(got["frames"])[-1][1] - np.array(got["frames"])[0][1]) > 0.5


def test_bad_gltf_outputs_are_clear_errors(tmp_path):
    motion = sinc.generate(["walk forward"], seconds=1.0)[0]
    with pytest.raises(sinc.SincError, match="cannot write glTF|No such file|cannot"):
        sinc.write_gltf(motion, tmp_path / "missing-dir" / "x.glb")
    with pytest.raises(sinc.SincError, match="cannot open character file"):
        sinc.write_gltf(motion, tmp_path / "x.glb", character=tmp_path / "none.sincchar")
