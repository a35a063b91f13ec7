"""Data-parallel training as users start it (docs/TRAINING.md): ranks are real processes of the
native sinc-train (and of `sinc train`), configured through torchrun's environment, on a small
real dataset (HDM05). One process with the doubled batch gives the same losses; a killed or a hung
rank stops the other with a clear error within the timeout; the run resumes from its last
checkpoint with another number of ranks; bad setups fail naming the problem, never hang."""
import json
import os
import signal
import socket
import subprocess
import sys
import time

import pytest

import sinc
from conftest import ROOT
from sinc import cli

PKG_PARENT = os.path.dirname(os.path.dirname(os.path.abspath(sinc.__file__)))
TRAIN = cli._native_tool("sinc-train")
pytestmark = pytest.mark.skipif(TRAIN is None, reason="native sinc-train not built")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    out = tmp_path_factory.mktemp("parallel") / "hdm05.bin"
    env = dict(os.environ, PYTHONPATH=PKG_PARENT)
    r = subprocess.run([sys.executable, "-m", "sinc", "data", "build", "--datasets", "hdm05", "--limit", "12",
                        "--out", str(out), "--quiet"], capture_output=True, text=True, env=env, timeout=600)
    if r.returncode != 0 and "not unpacked" in r.stderr:
        pytest.skip(r.stderr)
    assert r.returncode == 0, r.stderr
    return str(out)


def rank_env(rank, world, port, **extra):
    env = dict(os.environ, RANK=str(rank), WORLD_SIZE=str(world), LOCAL_RANK=str(rank),
               MASTER_ADDR="127.0.0.1", MASTER_PORT=str(port), PYTHONPATH=PKG_PARENT)
    env.update({k: str(v) for k, v in extra.items()})
    return env


COMMON = ["--epochs", "2", "--log-every", "1", "--crop-from-start", "--max-crop-seconds", "3", "--geometric-weight", "0.25",
          "--hard-clip-gamma", "1", "--hard-frame-gamma", "1", "--health-every", "0", "--checkpoint-minutes", "0"]


def losses(out):
    lines = [json.loads(line) for line in open(os.path.join(out, "train.jsonl"))]
    return {d["step"]: d["loss"]["total"] for d in lines if d["type"] == "step"}


def decoded(out):
    """The trained weights seen through the API: a mean generation of a fixed text, foot lock off."""
    import numpy as np
    model = sinc.load_model(os.path.join(out, "model.sinc"))
    m = sinc.generate(["walk forward"], seconds=2, model=model, mean=True, foot_lock=False)[0]
    return np.concatenate([np.asarray(m.poses).ravel(), np.asarray(m.trans).ravel()])


def start_ranks(commands, port, **extra):
    return [subprocess.Popen(cmd, env=rank_env(r, len(commands), port, **extra), stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True) for r, cmd in enumerate(commands)]


def test_two_ranks_of_the_tool_and_of_sinc_train_follow_one_process(dataset, tmp_path):
    one = str(tmp_path / "one")
    r = subprocess.run([TRAIN, "--data", dataset, "--out", one, "--batch-size", "4", *COMMON],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    # Rank 0 the native tool, rank 1 the Python command line: one job, one set of flags.
    two = str(tmp_path / "two")
    ranks = start_ranks([[TRAIN, "--data", dataset, "--out", two, "--batch-size", "2", *COMMON],
                         [sys.executable, "-m", "sinc", "train", "--data", dataset, "--out", str(tmp_path / "x"),
                          "--batch-size", "2", "--quiet", *COMMON]], free_port())
    for p in ranks:
        _, err = p.communicate(timeout=600)
        assert p.returncode == 0, err
    a_steps, b_steps = losses(one), losses(two)
    assert a_steps.keys() == b_steps.keys() and len(a_steps) >= 4
    for step, loss in a_steps.items():
        assert b_steps[step] == pytest.approx(loss, rel=1e-4), step
    a, b = decoded(one), decoded(two)
    assert abs(a - b).max() < 1e-3 * max(1.0, abs(a).max())
    config = next(json.loads(line) for line in open(os.path.join(two, "train.jsonl")) if '"config"' in line)
    assert config["world_size"] == 2 and config["batch_size"] == 2
    assert not os.path.exists(tmp_path / "x" / "train.jsonl")  # only rank 0 writes


def wait_for(path, timeout):
    t0 = time.time()
    while not os.path.exists(path):
        assert time.time() - t0 < timeout, f"{path} did not appear within {timeout} s"
        time.sleep(0.2)


@pytest.mark.parametrize("fault", ["killed", "hung"])
def test_a_rank_that_dies_or_hangs_stops_the_other_and_the_run_resumes(dataset, tmp_path, fault):
    out = str(tmp_path / "run")
    cmd = [TRAIN, "--data", dataset, "--out", out, "--batch-size", "2", "--epochs", "1000",
           "--checkpoint-minutes", "0.02", "--health-every", "0"]
    ranks = start_ranks([cmd, cmd[:4] + [str(tmp_path / "other")] + cmd[5:]], free_port(), SINC_PARALLEL_TIMEOUT=10)
    try:
        wait_for(os.path.join(out, "resume.state"), 300)
        time.sleep(2)
        os.kill(ranks[1].pid, signal.SIGKILL if fault == "killed" else signal.SIGSTOP)
        t0 = time.time()
        _, err = ranks[0].communicate(timeout=90)
        waited = time.time() - t0
    finally:
        for p in ranks:
            if p.poll() is None:
                p.kill()
                p.wait()
    assert ranks[0].returncode == 1, err
    assert waited < 60, waited
    assert "rank 0 of 2" in err and "another rank stopped" in err, err
    state = dict(line.split() for line in open(os.path.join(out, "resume.state")))
    saved = int(state["global_step"])
    # One process with the same global batch continues from the last checkpoint.
    r = subprocess.run([TRAIN, "--data", dataset, "--out", out, "--batch-size", "4", "--epochs", "1000",
                        "--max-minutes", "0.1", "--resume", "--health-every", "0"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert f"resumed at epoch {state['epoch']} step {saved}" in r.stderr, r.stderr
    resumed = [json.loads(line) for line in open(os.path.join(out, "train.jsonl"))]
    assert any(d["type"] == "resume" and d["step"] == saved for d in resumed)


def test_bad_parallel_setups_fail_naming_the_problem(dataset, tmp_path):
    base = [TRAIN, "--data", dataset, "--out", str(tmp_path / "m"), "--epochs", "1"]
    # A rank whose rank 0 never comes: the rendezvous gives up after the timeout.
    port = free_port()
    t0 = time.time()
    r = subprocess.run(base, env=rank_env(1, 2, port, SINC_PARALLEL_TIMEOUT=3), capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 1 and f"did not meet at 127.0.0.1:{port} within 3 s" in r.stderr, r.stderr
    assert time.time() - t0 < 60
    # RANK outside [0, WORLD_SIZE - 1]; a malformed WORLD_SIZE; a port out of range.
    r = subprocess.run(base, env=rank_env(2, 2, free_port()), capture_output=True, text=True, timeout=120)
    assert r.returncode == 1 and "RANK (--rank) must be in [0, WORLD_SIZE - 1] = [0, 1], got 2" in r.stderr, r.stderr
    r = subprocess.run(base, env=dict(rank_env(0, 2, free_port()), WORLD_SIZE="two"), capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 2 and "--world-size" in r.stderr and "two" in r.stderr, r.stderr
    r = subprocess.run(base + ["--master-port", "70000"], env=rank_env(0, 2, 1), capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 1 and "MASTER_PORT" in r.stderr, r.stderr
    # Ranks started with different flags: both stop, naming it.
    ranks = start_ranks([base + ["--batch-size", "2"], base[:4] + [str(tmp_path / "n"), "--epochs", "1",
                                                                   "--batch-size", "3"]], free_port())
    for p in ranks:
        _, err = p.communicate(timeout=300)
        assert p.returncode == 1 and "different training flags" in err, err
    # The same through `sinc train`: the Python command line reads the same environment.
    env = dict(rank_env(2, 2, free_port()))
    r = subprocess.run([sys.executable, "-m", "sinc", "train", "--data", dataset, "--out", str(tmp_path / "p"),
                        "--epochs", "1", "--quiet"], env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 1 and "RANK" in r.stderr, r.stderr


def test_the_helper_script_starts_local_ranks(dataset, tmp_path):
    out = str(tmp_path / "s")
    r = subprocess.run(["bash", os.path.join(ROOT, "scripts", "train-parallel.sh"), "2", "--data", dataset,
                        "--out", out, "--batch-size", "2", "--epochs", "1", "--health-every", "0"],
                       capture_output=True, text=True, timeout=600, env=dict(os.environ, SINC_BUILD=os.path.relpath(
                           os.path.dirname(TRAIN), ROOT)))
    assert r.returncode == 0, r.stderr
    config = next(json.loads(line) for line in open(os.path.join(out, "train.jsonl")) if '"config"' in line)
    assert config["world_size"] == 2
    r = subprocess.run(["bash", os.path.join(ROOT, "scripts", "train-parallel.sh"), "zero"], capture_output=True,
                       text=True)
    assert r.returncode == 2 and "usage" in r.stderr
