"""pytest setup for the `sinc` package: run as `PYTHONPATH=python /usr/bin/python3 -m pytest tests/python`."""
import glob
import os

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def data_cache() -> str:
    return os.environ.get("SINC_DATA_CACHE") or os.path.join(ROOT, "build", "data-cache")


def _first(pattern: str) -> str:
    files = sorted(glob.glob(os.path.join(data_cache(), pattern)))
    if not files:
        pytest.skip(f"real data not unpacked: no {pattern} under {data_cache()}")
    return files[0]


@pytest.fixture
def walk_bvh():
    return _first("bandai-namco-2/*/data/*_walk_normal_00*.bvh")


@pytest.fixture
def wave_bvh():
    return _first("bandai-namco-2/*/data/*_wave-right-hand_normal_00*.bvh")


@pytest.fixture
def hdm05_amc():
    return _first("hdm05-subset/*/*/*/*.amc")


@pytest.fixture
def model():
    """The shipped default (missing it is a failure, not a skip), or SINC_CANDIDATE_MODEL: a
    checkpoint to try the model-dependent tests on before shipping it."""
    import sinc
    return sinc.load_model(os.environ.get("SINC_CANDIDATE_MODEL") or None)
