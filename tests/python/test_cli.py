"""The command line: help, exit codes, real work through `python3 -m sinc`."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import sinc

PKG_PARENT = os.path.dirname(os.path.dirname(os.path.abspath(sinc.__file__)))


def run(*args, cwd=None):
    env = dict(os.environ, PYTHONPATH=PKG_PARENT + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.run([sys.executable, "-m", "sinc", *args], capture_output=True, text=True, env=env,
                          cwd=cwd, timeout=300)


@pytest.mark.parametrize("command", ["generate", "label", "compose", "data", "train"])
def test_every_command_has_help(command):
    r = run(command, "--help")
    assert r.returncode == 0
    assert "usage: sinc " + command in r.stdout


def test_usage_errors_exit_2():
    assert run().returncode == 2
    assert run("dance").returncode == 2
    assert run("compose", "a.bvh").returncode == 2


def test_label_prints_parts_and_json():
    r = run("label", "wave with the right hand", "--json")
    assert r.returncode == 0, r.stderr
    scores = json.loads(r.stdout)["wave with the right hand"]
    assert scores["right_arm"] >= 0.5 > scores["left_arm"] and all(0 <= v <= 1 for v in scores.values())
    r = run("label", "raise the left hand")
    assert r.returncode == 0 and r.stdout.startswith("raise the left hand: left_arm   [global 0.")
    assert "right_arm 0.0" in r.stdout


def test_empty_text_is_a_clear_failure():
    r = run("label", " ")
    assert r.returncode == 1
    assert "sinc label: error:" in r.stderr and "empty" in r.stderr


def test_compose_files(tmp_path, walk_bvh, wave_bvh):
    out = tmp_path / "both.npz"
    r = run("compose", walk_bvh, wave_bvh, "--parts-a", "walk", "--parts-b", "right_arm", "--fps", "20",
            "--out", str(out))
    assert r.returncode == 0, r.stderr
    m = sinc.load_npz(out)
    assert m.fps == 20 and m.frames > 20
    assert "overlay parts right_arm" in r.stderr


def test_compose_missing_file_fails_cleanly(tmp_path):
    r = run("compose", str(tmp_path / "nope.bvh"), str(tmp_path / "nope2.bvh"), "--parts-a", "walk",
            "--parts-b", "wave", "--out", str(tmp_path / "x.npz"))
    assert r.returncode == 1 and "nope.bvh" in r.stderr and "Traceback" not in r.stderr


def test_data_summary_of_a_missing_file_fails_cleanly(tmp_path):
    r = run("data", "summary", str(tmp_path / "missing.bin"))
    assert r.returncode == 1 and "missing.bin" in r.stderr


def test_data_build_small(tmp_path):
    from conftest import data_cache
    cache = data_cache()
    if not os.path.isdir(os.path.join(cache, "bandai-namco-2")):
        pytest.skip("Bandai-Namco set 2 not unpacked")
    out = tmp_path / "tiny.bin"
    r = run("data", "build", "--cache", cache, "--datasets", "bandai2", "--limit", "6", "--out", str(out),
            "--shared", str(tmp_path))
    assert r.returncode == 0, r.stderr
    assert out.stat().st_size > 1000
    r = run("data", "summary", str(out))
    assert r.returncode == 0 and "bandai2" in r.stdout


def test_generate_with_the_default_model_or_a_missing_one(tmp_path):
    r = run("generate", "walk", "--model", str(tmp_path / "none.sinc"), "--out", str(tmp_path / "x"))
    assert r.returncode == 1 and "none.sinc" in r.stderr and "Traceback" not in r.stderr
    assert not any(tmp_path.iterdir())
    r = run("generate", "walk in a circle", "wave with the right hand", "--seconds", "2", "--out",
            str(tmp_path / "w"), "--format", "npz,bvh")
    assert r.returncode == 0, r.stderr
    m = sinc.load_npz(tmp_path / "w.npz")
    assert np.isfinite(m.poses).all()
    assert sinc.load_bvh(tmp_path / "w.bvh").frames == m.frames


def test_train_on_a_missing_dataset_fails_cleanly(tmp_path):
    r = run("train", "--data", str(tmp_path / "none.bin"), "--out", str(tmp_path / "m"), "--max-minutes", "0.1")
    assert r.returncode == 1 and "none.bin" in r.stderr and "Traceback" not in r.stderr


def test_eval_forwards_to_the_native_tool():
    r = run("eval", "--help")
    assert r.returncode == 0, r.stderr
    assert "usage: sinc-eval" in (r.stdout + r.stderr).lower()


def test_generate_named_outputs(tmp_path):
    r = run("generate", "walk forwards", "--seconds", "1.5", "--out", str(tmp_path / "a.npz"),
            "--bvh", str(tmp_path / "b.bvh"), "--png", str(tmp_path / "c.png"))
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.npz", "b.bvh", "c.png"]
    r = run("generate", "walk", "--samples", "2", "--out", str(tmp_path / "s"), "--format", "npz,mp4")
    assert r.returncode == 1 and "mp4" in r.stderr


def test_sinc_train_has_every_option_of_the_native_sinc_train():
    """One source of truth: `sinc train` is built from sinc-train's option names (cli.TRAIN_OPTIONS
    onto sinc._native.TrainParams); no option of the native tool is missing."""
    import re
    import shutil
    from sinc import cli
    tool = cli._native_tool("sinc-train")
    if tool is None:
        pytest.skip("native sinc-train not built")
    native = subprocess.run([tool, "--help"], capture_output=True, text=True)
    native_options = set(re.findall(r"--[a-z][a-z-]+", native.stdout + native.stderr)) - {"--help"}
    ours = run("train", "--help")
    assert ours.returncode == 0, ours.stderr
    python_options = set(re.findall(r"--[a-z][a-z-]+", ours.stdout))
    assert len(native_options) >= 30
    assert native_options <= python_options, sorted(native_options - python_options)


def test_sinc_train_passes_its_options_to_the_trainer(tmp_path):
    import json
    data = tmp_path / "hdm05.bin"
    r = run("data", "build", "--datasets", "hdm05", "--limit", "6", "--out", str(data), "--quiet")
    assert r.returncode == 0, r.stderr
    out = tmp_path / "m"
    r = run("train", "--data", str(data), "--out", str(out), "--epochs", "1", "--batch-size", "4",
            "--focus", "kickLFront1Reps:2", "--content-floor", "3", "--geometric-weight", "0.25",
            "--learning-rate", "0.0001", "--time-warp", "1.2", "--time-warp-contents", "kickLFront1Reps",
            "--amplitude", "1.25", "--amplitude-contents", "kickLFront1Reps",
            "--delay-start", "1.5", "--delay-start-contents", "kickLFront1Reps",
            "--hold-end", "2", "--hold-end-contents", "kickLFront1Reps,squat1Reps", "--quiet")
    assert r.returncode == 0, r.stderr
    config = next(json.loads(line) for line in open(out / "train.jsonl") if '"config"' in line)
    assert config["focus_contents"] == ["kickLFront1Reps:2"] and config["content_floor"] == 3
    assert config["geometric_weight"] == 0.25
    assert config["time_warp"] == 1.2 and config["time_warp_contents"] == ["kickLFront1Reps"]
    assert config["amplitude"] == 1.25 and config["amplitude_contents"] == ["kickLFront1Reps"]
    assert config["delay_start_seconds"] == 1.5 and config["delay_start_contents"] == ["kickLFront1Reps"]
    assert config["hold_end_seconds"] == 2 and config["hold_end_contents"] == ["kickLFront1Reps", "squat1Reps"]
    resume = [json.loads(line) for line in open(out / "train.jsonl") if '"resume"' in line]
    assert resume == []
    r = run("train", "--data", str(data), "--out", str(out), "--content-floor", "-1", "--quiet")
    assert r.returncode == 1 and "content_floor" in r.stderr


def test_one_compose_seed_and_parts_give_the_same_motion_in_api_cli_and_add_on(tmp_path):
    """The same actions, seed and parts: bit-identical motion through sinc.generate, `sinc generate`
    and the add-on's generation (which hands its part toggles to the same core compose)."""
    import importlib.util
    from conftest import ROOT
    actions = ["walk forward", "wave with the right hand"]
    parts = [["global", "left_leg", "right_leg"], ["torso", "right_arm"]]  # the wave brings its torso
    api = sinc.generate(actions, seconds=2, seed=11, method="compose", parts=parts)[0]
    r = run("generate", *actions, "--seconds", "2", "--seed", "11", "--method", "compose",
            "--parts", ";".join(",".join(p) for p in parts), "--out", str(tmp_path / "c.npz"), "--format", "npz")
    assert r.returncode == 0, r.stderr
    cli_motion = sinc.load_npz(tmp_path / "c.npz")
    spec = importlib.util.spec_from_file_location("sinc_addon_generation", os.path.join(ROOT, "addon", "generation.py"))
    generation = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(generation)
    toggles = [[name in p for name in sinc.PART_NAMES] for p in parts]
    _, addon = generation.generate_motions(actions, toggles, seconds=2, seed=11, method="compose")
    for other in (cli_motion, addon[0]):
        assert np.array_equal(np.asarray(api.poses), np.asarray(other.poses))
        assert np.array_equal(np.asarray(api.trans), np.asarray(other.trans))
    # the parts matter: the labeler's give another motion
    labeler = sinc.generate(actions, seconds=2, seed=11, method="compose")[0]
    assert not np.array_equal(np.asarray(api.poses), np.asarray(labeler.poses))
    with pytest.raises(sinc.SincError, match="has no body part selected"):
        sinc.generate(actions, seconds=2, method="compose", parts=[parts[0], []])


def test_native_tools_check_numbers_and_generate_their_help(tmp_path):
    """The sinc-* tools declare their options (CLI11): --help is generated from them, an integer
    option refuses "2.7" (once cast to 2 without a word), a bad command line exits 2."""
    from sinc import cli
    tool = cli._native_tool("sinc-train")
    if tool is None:
        pytest.skip("native sinc-train not built")
    r = subprocess.run([tool, "--help"], capture_output=True, text=True)
    assert r.returncode == 0 and "--hard-clip-gamma" in r.stdout and "--epochs" in r.stdout, r.stderr
    r = subprocess.run([tool, "--out", str(tmp_path / "m"), "--epochs", "2.7"], capture_output=True, text=True)
    assert r.returncode == 2 and "--epochs" in r.stderr and "2.7" in r.stderr, r.stderr
    assert not (tmp_path / "m").exists()
    r = subprocess.run([tool, "--out", str(tmp_path / "m"), "--no-such-option"], capture_output=True, text=True)
    assert r.returncode == 2 and "--no-such-option" in r.stderr, r.stderr
    generate = cli._native_tool("sinc-generate")
    r = subprocess.run([generate, "walk", "--samples", "two", "--out", str(tmp_path / "a.npz")],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "--samples" in r.stderr, r.stderr


def test_eval_json_keeps_quotes_and_backslashes(tmp_path):
    """sinc-eval's JSON (nlohmann-json) round-trips a model path with a quote and a backslash."""
    import shutil
    from sinc import cli
    from conftest import ROOT
    tool = cli._native_tool("sinc-eval")
    if tool is None:
        pytest.skip("native sinc-eval not built")
    data = tmp_path / "bandai2.bin"
    r = run("data", "build", "--datasets", "bandai2", "--limit", "40", "--out", str(data), "--quiet")
    assert r.returncode == 0, r.stderr
    odd = tmp_path / 'a "quoted" \\ folder'
    odd.mkdir()
    model = odd / "model.sinc"
    shutil.copy(os.path.join(ROOT, "models", "default", "model.sinc"), model)
    out = tmp_path / "eval.json"
    r = subprocess.run([tool, "--model", str(model), "--data", str(data), "--set", "single", "--limit", "2",
                        "--no-evaluator", "--json", str(out)], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    with open(out) as f:
        result = json.load(f)
    assert result["model"] == str(model)
    items = result["sets"][0]["per_item"]
    assert len(items) == 2 and all(isinstance(i["text"], str) and i["text"] for i in items)
