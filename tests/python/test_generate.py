"""Generation through the package (skipped until the default model exists)."""
import numpy as np
import pytest

import sinc


def test_generate_without_a_model_build_or_file_says_so(monkeypatch, tmp_path):
    monkeypatch.setattr(sinc.api, "default_model_path", lambda: tmp_path / "missing.sinc")
    with pytest.raises(sinc.SincError, match="no model"):
        sinc.generate("walk")


def test_generate_checks_arguments():
    with pytest.raises(sinc.SincError, match="actions"):
        sinc.generate([])
    with pytest.raises(sinc.SincError, match="actions"):
        sinc.generate(["walk", "  "])
    with pytest.raises(sinc.SincError, match="method"):
        sinc.generate("walk", method="magic")


def test_generate_returns_samples_at_the_model_rate(model):
    motions = sinc.generate(["walk in a circle", "wave with the right hand"], seconds=2.0, samples=2, seed=1)
    assert len(motions) == 2
    for m in motions:
        assert m.fps == model.fps and m.frames == round(2.0 * model.fps)
        assert m.text == "walk in a circle and wave with the right hand at the same time"
        assert np.isfinite(m.poses).all()
    assert not np.allclose(motions[0].poses, motions[1].poses)


def test_generate_is_deterministic_per_seed(model):
    a = sinc.generate("walk forwards", seconds=1.0, seed=7)[0]
    b = sinc.generate("walk forwards", seconds=1.0, seed=7)[0]
    np.testing.assert_array_equal(a.poses, b.poses)


@pytest.mark.parametrize("kwargs", [dict(seconds=0), dict(seconds=1000), dict(samples=0), dict(samples=10 ** 6)])
def test_generate_rejects_absurd_values(model, kwargs):
    with pytest.raises(sinc.SincError):
        sinc.generate("walk", **kwargs)


def test_compose_method_runs(model):
    m = sinc.generate(["walk forwards", "wave with the right hand"], seconds=1.5, method="compose")[0]
    assert m.frames > 0


def _pelvis_travel(motion) -> float:
    p = sinc.forward_kinematics(motion)[:, 0, :2]
    return float(np.linalg.norm(p[-1] - p[0]))


def test_reconstruct_goes_through_the_motion_branch(model, walk_bvh, wave_bvh):
    walk = sinc.load_bvh(walk_bvh).slice(0, 150)  # 5 s at the file's 30 fps
    wave = sinc.load_bvh(wave_bvh).slice(0, 150)
    rec_walk, rec_wave = sinc.reconstruct(walk, model=model), sinc.reconstruct(wave, model=model)
    assert rec_walk.fps == model.fps and rec_walk.frames == walk.resample(model.fps).frames
    assert np.isfinite(rec_walk.poses).all()
    # the latent carries what the clip does: the walk travels, the wave stays put
    assert _pelvis_travel(walk) > 2.0 and _pelvis_travel(wave) < 0.5
    assert _pelvis_travel(rec_walk) > 2.0 and _pelvis_travel(rec_wave) < 0.5
    z = model.encode_motion([walk.resample(model.fps), wave.resample(model.fps)])
    assert z.shape == (2, model.config["latent_dim"])
    np.testing.assert_array_equal(model.decode(z[:1], 10)[0].poses, model.decode(z[:1], 10)[0].poses)


def test_reconstruct_and_decode_reject_bad_input(model, walk_bvh):
    walk = sinc.load_bvh(walk_bvh)
    with pytest.raises(sinc.SincError, match="fps"):
        model.encode_motion([walk])  # the file's 30 fps, not the model's
    with pytest.raises(sinc.SincError, match="no motion"):
        model.encode_motion([])
    with pytest.raises(sinc.SincError, match="frames"):
        n = model.config["max_frames"] + 1
        model.encode_motion([sinc.Motion(np.zeros((n, 22, 3)), np.zeros((n, 3)), model.fps)])
    with pytest.raises(sinc.SincError, match="z"):
        model.decode(np.zeros((1, 3), np.float32), 10)
    with pytest.raises(sinc.SincError, match="frames"):
        model.decode(np.zeros((1, model.config["latent_dim"]), np.float32), 0)
