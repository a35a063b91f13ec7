"""Every reader's error path, on hostile bytes: a SincError whose message names the file and the
problem (issue "Free wording and hostile input": 100 random bytes once gave an empty message)."""
import random

import pytest

import sinc

# What random garbage must never do: give an empty message, or one without the file's name.
HOSTILE = {
    "random": bytes(random.Random(1).randrange(256) for _ in range(100)),
    "invalid-utf8-token": b"\xff\xfe\x80HIERARCHY\n",
    "control-chars": b"HIERARCHY\nROOT \x01\x02\x1b[31m\n{\n",
    "empty": b"",
    "zeros": bytes(64),
    "huge-token": b"X" * 100000,
}


def _readers(tmp_path):
    asf = tmp_path / "skeleton.asf"
    asf.write_bytes(HOSTILE["random"])
    return {
        ".bvh": sinc.load_bvh,
        ".npz": sinc.load_npz,
        ".amc": lambda p: sinc.load_amc(p, asf=asf),
        ".sinc": sinc.load_model,
        ".json": sinc.load_timeline,
    }


@pytest.mark.parametrize("kind", sorted(HOSTILE))
@pytest.mark.parametrize("ext", [".bvh", ".npz", ".amc", ".sinc", ".json"])
def test_hostile_bytes_give_a_message_naming_the_file(tmp_path, kind, ext):
    path = tmp_path / f"hostile-{kind}{ext}"
    path.write_bytes(HOSTILE[kind])
    with pytest.raises(sinc.SincError) as info:
        _readers(tmp_path)[ext](path)
    message = str(info.value)
    assert message.strip(), "empty error message"
    assert path.name in message or "skeleton.asf" in message, message
    assert len(message) < 2200, "an error message quotes the whole file"
    assert "\x1b" not in message and "\x01" not in message


def test_generic_loader_names_the_file_too(tmp_path):
    for ext in (".bvh", ".npz"):
        p = tmp_path / f"r{ext}"
        p.write_bytes(HOSTILE["random"])
        with pytest.raises(sinc.SincError, match=p.name):
            sinc.load(p)


def test_invalid_utf8_is_escaped_not_dropped(tmp_path):
    p = tmp_path / "bad.bvh"
    p.write_bytes(b"\xff\xfeabc\n")
    with pytest.raises(sinc.SincError) as info:
        sinc.load_bvh(p)
    assert "\\xFF\\xFEabc" in str(info.value)


@pytest.mark.parametrize("kwargs, message", [
    ({"seed": -1}, r"seed: must be in \[0, 2\*\*64\), got -1"),
    ({"seed": 2 ** 70}, r"seed: must be in \[0, 2\*\*64\)"),
    ({"seed": 1.5}, r"seed: must be an integer"),
    ({"seed": True}, r"seed: must be an integer"),
    ({"temperature": -5}, r"temperature: must be in \[0, 10\]"),
    ({"temperature": float("nan")}, r"temperature: must be in \[0, 10\]"),
    ({"temperature": "hot"}, r"temperature: must be a number"),
])
def test_generate_names_the_bad_seed_or_temperature(model, kwargs, message):
    with pytest.raises(sinc.SincError, match=message):
        sinc.generate("walk forward", seconds=1, model=model, **kwargs)


def test_seed_extremes_and_numpy_seeds_are_accepted(model):
    import numpy as np
    a = sinc.generate("walk forward", seconds=1, seed=np.int64(3), model=model)[0]
    b = sinc.generate("walk forward", seconds=1, seed=3, model=model)[0]
    assert np.array_equal(np.asarray(a.poses), np.asarray(b.poses))
    assert sinc.generate("walk forward", seconds=1, seed=2 ** 64 - 1, model=model)
    with pytest.raises(sinc.SincError, match="seed"):
        sinc.generate_timeline([{"text": "walk forward", "start": 0, "end": 1}], seed=-3, model=model)
