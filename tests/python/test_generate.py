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
