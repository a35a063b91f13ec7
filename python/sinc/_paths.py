"""Where the shipped artefacts live: the default model and the word-vector store.

Looked up in this order: $SINC_MODELS_DIR; ``sinc/models/`` inside the installed package
(pip install and the add-on zip ship them there); the source tree's ``models/`` folder (for
``PYTHONPATH=python``). The result is exported as SINC_MODELS_DIR so the native side, which
reads that variable, finds the same files.
"""
from __future__ import annotations

import os
from pathlib import Path

WORD_VECTORS_FILE = "word-vectors-100d.bin"
DEFAULT_MODEL = Path("default") / "model.sinc"


def _candidates() -> list[Path]:
    here = Path(__file__).resolve().parent
    return [here / "models", here.parent.parent / "models"]


def find_models_dir() -> Path | None:
    """The models folder in use, or None when none of the candidates holds anything."""
    env = os.environ.get("SINC_MODELS_DIR")
    if env:
        return Path(env)
    for cand in _candidates():
        if (cand / WORD_VECTORS_FILE).is_file() or (cand / DEFAULT_MODEL).is_file():
            return cand
    return None


def export_models_dir() -> None:
    """Sets SINC_MODELS_DIR for the native side when the user has not set it."""
    if os.environ.get("SINC_MODELS_DIR"):
        return
    found = find_models_dir()
    if found is not None:
        os.environ["SINC_MODELS_DIR"] = str(found)


def default_model_path() -> Path | None:
    base = find_models_dir()
    return None if base is None else base / DEFAULT_MODEL
