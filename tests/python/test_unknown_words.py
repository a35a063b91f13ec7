"""Text that is not understood is said so: an error when no word is known (unless allowed), a
SincWarning naming the skipped words when some are unknown, and a flag on the result."""
import json
import os
import subprocess
import sys
import warnings

import pytest

import sinc

PKG_PARENT = os.path.dirname(os.path.dirname(os.path.abspath(sinc.__file__)))


def run_cli(*args):
    env = dict(os.environ, PYTHONPATH=PKG_PARENT + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.run([sys.executable, "-m", "sinc", *args], capture_output=True, text=True, env=env, timeout=300)


def test_model_lists_unknown_words(model):
    assert model.unknown_words("walk forward") == []
    assert model.unknown_words("walk blorfly forward blorfly") == ["blorfly"]
    assert model.unknown_words("walk in a circle") == []  # single letters are not reported


def test_no_known_word_is_an_error_naming_the_words(model):
    with pytest.raises(sinc.SincError, match=r"no word is known.*xqzv, blorf"):
        sinc.generate(["xqzv blorf"], seconds=1, model=model)
    with pytest.raises(sinc.SincError, match="xqzv"):
        sinc.generate(["walk forward", "xqzv"], seconds=1, model=model)
    with pytest.raises(sinc.SincError, match="no word is known"):
        sinc.generate(["a xqzv"], seconds=1, model=model)


def test_allowed_unknown_text_gives_the_generic_motion_with_a_warning(model):
    with pytest.warns(sinc.SincWarning, match="xqzv, blorf"):
        m = sinc.generate(["xqzv blorf"], seconds=1, model=model, allow_unknown=True)[0]
    assert m.frames == 20 and m.unknown_words == ["xqzv", "blorf"]


def test_partly_unknown_text_warns_and_flags_the_result(model):
    with pytest.warns(sinc.SincWarning, match="blorfly"):
        m = sinc.generate(["walk blorfly"], seconds=1, model=model)[0]
    assert m.unknown_words == ["blorfly"]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # known text: no warning at all
        assert sinc.generate(["walk forward"], seconds=1, model=model)[0].unknown_words == []


def test_timelines_check_their_entries(model):
    with pytest.raises(sinc.SincError, match="xqzv"):
        sinc.generate_timeline([{"text": "xqzv", "start": 0, "end": 2}], model=model)
    with pytest.warns(sinc.SincWarning, match="blorfly"):
        m = sinc.generate_timeline([{"text": "walk blorfly", "start": 0, "end": 2}], model=model)[0]
    assert m.unknown_words == ["blorfly"]


def test_cli_warns_on_stderr_and_fails_on_no_known_word(tmp_path):
    r = run_cli("generate", "walk blorfly", "--seconds", "1", "--out", str(tmp_path / "a.npz"))
    assert r.returncode == 0, r.stderr
    assert "sinc generate: warning: text 'walk blorfly': unknown words skipped: blorfly" in r.stderr
    r = run_cli("generate", "xqzv blorf", "--seconds", "1", "--out", str(tmp_path / "b.npz"))
    assert r.returncode == 1 and "no word is known" in r.stderr and not (tmp_path / "b.npz").exists()
    r = run_cli("generate", "xqzv blorf", "--seconds", "1", "--allow-unknown", "--out", str(tmp_path / "c.npz"))
    assert r.returncode == 0 and "warning" in r.stderr and (tmp_path / "c.npz").exists()
    shot = tmp_path / "shot.json"
    shot.write_text(json.dumps({"entries": [{"text": "xqzv", "start": 0, "end": 1}]}))
    r = run_cli("timeline", str(shot), "--out", str(tmp_path / "t.npz"))
    assert r.returncode == 1 and "xqzv" in r.stderr
