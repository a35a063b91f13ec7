"""addon/batch.py run as a farm would: a separate headless Blender, exit codes, written files."""
import os
import subprocess

import pytest
from conftest import ROOT, bpy

import sinc


def run_batch(*args, timeout=300, user_scripts=None):
    env = dict(os.environ)
    if user_scripts is not None:  # a user folder without the add-on: batch.py runs from the source tree
        env["BLENDER_USER_SCRIPTS"] = str(user_scripts)
    # the child Blender imports the same `sinc` as this one
    env["PYTHONPATH"] = os.path.dirname(os.path.dirname(os.path.abspath(sinc.__file__)))
    cmd = [bpy.app.binary_path, "-b", "--factory-startup", "--python", os.path.join(ROOT, "addon", "batch.py"), "--",
           *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)


def test_batch_puts_motions_on_armatures_and_writes_files(tmp_path, bandai_bvh, bandai_wave_bvh):
    out = tmp_path / "both.blend"
    r = run_batch("--motion", bandai_bvh, "--motion", bandai_wave_bvh, "--out", str(out), "--npz",
                  str(tmp_path / "m.npz"), "--bvh", str(tmp_path / "m.bvh"))
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    assert "Traceback" not in r.stdout + r.stderr  # no noise from probing add-on module names
    assert out.stat().st_size > 10000
    for name in ("m_1.npz", "m_2.npz", "m_1.bvh", "m_2.bvh"):
        assert (tmp_path / name).is_file(), name
    assert sinc.load_npz(tmp_path / "m_1.npz").frames == sinc.load_bvh(bandai_bvh).frames


def test_batch_runs_from_the_source_tree_without_noise(tmp_path, bandai_wave_bvh):
    (tmp_path / "scripts" / "addons").mkdir(parents=True)
    r = run_batch("--motion", bandai_wave_bvh, "--out", str(tmp_path / "w.blend"), user_scripts=tmp_path / "scripts")
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    assert "Traceback" not in r.stdout + r.stderr  # probing add-on module names prints nothing
    assert (tmp_path / "w.blend").stat().st_size > 10000


def test_batch_usage_error_exits_non_zero(tmp_path):
    r = run_batch("--out", str(tmp_path / "x.blend"))
    assert r.returncode != 0
    assert "--action" in r.stderr


def test_batch_failure_is_reported_and_exits_1(tmp_path):
    r = run_batch("--motion", str(tmp_path / "missing.bvh"), "--out", str(tmp_path / "x.blend"))
    assert r.returncode == 1
    assert "missing.bvh" in r.stderr
    assert not (tmp_path / "x.blend").exists()
