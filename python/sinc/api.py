"""The public Python API of SINC: thin, typed wrappers over the native core (no maths here).

    import sinc
    walk = sinc.load_bvh("walk.bvh", fps=20)          # any known mocap skeleton -> SMPL-22
    wave = sinc.load_npz("wave.npz")
    both = sinc.compose(walk, wave, parts_a="walk", parts_b=["right_arm"])
    both.save_bvh("both.bvh")
    motions = sinc.generate(["walk in a circle", "wave with the right hand"], seconds=5, samples=3)
"""
from __future__ import annotations

import operator
import os
import threading
import warnings
from pathlib import Path
from typing import Iterable, Mapping, Sequence, Union

from . import _native, _paths
from ._native import Motion, SincError

PathLike = Union[str, "os.PathLike[str]"]


class SincWarning(UserWarning):
    """The input was used, but not all of it was understood (e.g. words the model does not know)."""
# A part selection: {"left_arm": True, ...}, a list of part names, or an action text to label.
Parts = Union[Mapping[str, Union[bool, float]], Sequence[str], str]  # bools, label_parts scores, names or a text

PART_NAMES: tuple[str, ...] = tuple(_native.part_names())
JOINT_NAMES: tuple[str, ...] = tuple(_native.joint_names())
METHODS: tuple[str, ...] = ("sinc", "compose", "single")


def _fspath(path: PathLike) -> str:
    return os.fspath(path)


# ---- motion files -------------------------------------------------------------------------

def load_npz(path: PathLike) -> Motion:
    """Reads an AMASS-style .npz (poses (T, >=66) axis-angle, trans (T, 3), mocap_framerate)."""
    return _native.load_npz(_fspath(path))


def load_bvh(path: PathLike, fps: float | None = None) -> Motion:
    """Reads a BVH file: our SMPL skeleton directly, known mocap skeletons (Bandai-Namco,
    CMU CC_Base) retargeted to SMPL-22. ``fps`` resamples; None keeps the file's rate."""
    return _native.load_bvh(_fspath(path), 0.0 if fps is None else float(fps))


def load_amc(path: PathLike, asf: PathLike | None = None, fps: float | None = None,
             source_fps: float = 120.0) -> Motion:
    """Reads an ASF/AMC take (HDM05) retargeted to SMPL-22; the .asf beside it is found
    when ``asf`` is None."""
    return _native.load_amc(_fspath(path), None if asf is None else _fspath(asf),
                            0.0 if fps is None else float(fps), float(source_fps))


def load(path: PathLike) -> Motion:
    """Any motion file by its extension: .npz, .bvh or .amc."""
    return _native.load_motion(_fspath(path))


# ---- body parts ---------------------------------------------------------------------------

PART_THRESHOLD = 0.5  # a part is involved when its label_parts score is >= this


def label_parts(text: str) -> dict[str, float]:
    """Which body parts an action involves, by our offline labeler.

    Returns a dict with exactly the keys global, torso, left_arm, right_arm, left_leg,
    right_leg, each a score in [0, 1]; a part is involved when its score >= 0.5
    (``involved_parts`` applies that rule). compose() accepts this dict as it is."""
    if not isinstance(text, str):
        raise TypeError("label_parts: text must be a str")
    return _native.label_parts(text)


def involved_parts(parts: Parts) -> list[str]:
    """The names of the involved parts, in PART_NAMES order, of a label_parts dict (score
    >= 0.5), a dict of part -> bool, a list of names or an action text."""
    chosen = _native.normalize_parts(label_parts(parts) if isinstance(parts, str) else parts)
    return [name for name in PART_NAMES if chosen[name]]


def _parts_of(parts: Parts | None, motion: Motion, name: str) -> dict[str, bool]:
    if parts is None:
        text = getattr(motion, "text", None)
        if not text:
            raise SincError(f"{name}: give the body parts (dict, list of names or an action text); "
                            "the motion carries no text to label")
        parts = text
    if isinstance(parts, str):
        parts = label_parts(parts)
    return _native.normalize_parts(parts)


# ---- composition --------------------------------------------------------------------------

def compose(a: Motion, b: Motion, parts_a: Parts | None = None, parts_b: Parts | None = None,
            trim: str = "start") -> Motion:
    """Composites two motions by body parts (the SINC reference algorithm).

    ``parts_a``/``parts_b`` are dicts or lists of part names, or action texts that the
    labeler turns into parts; None labels the motion's ``text`` attribute (set by generate).
    ``trim``: "start" (keep the start of the longer motion) or "centered". The result's
    ``compose_info`` attribute says which motion provided each joint."""
    pa = _parts_of(parts_a, a, "parts_a")
    pb = _parts_of(parts_b, b, "parts_b")
    motion, info = _native.compose(a, b, pa, pb, trim)
    texts = [t for t in (getattr(a, "text", None), getattr(b, "text", None)) if t]
    if texts:
        motion.text = " + ".join(texts)
    motion.compose_info = info
    return motion


# ---- model --------------------------------------------------------------------------------

_model_lock = threading.Lock()
_default_models: dict[str, object] = {}


def default_model_path() -> Path | None:
    """Path of the shipped default model (it may not exist yet)."""
    return _paths.default_model_path()


def load_model(path: PathLike | None = None):
    """Loads a model checkpoint (default: the shipped default model). Cached per path."""
    if path is None:
        path = default_model_path()
        if path is None or not Path(path).is_file():
            raise SincError("no model yet: the default model was not found "
                            f"(looked for {path or 'models/default/model.sinc'}; set SINC_MODELS_DIR "
                            "or pass a checkpoint path)")
    key = str(Path(path).resolve())
    with _model_lock:
        model = _default_models.get(key)
        if model is None:
            if not _default_models:  # one intra-op thread is fastest on small CPUs (DESIGN §4)
                _native.set_num_threads(int(os.environ.get("SINC_THREADS", "1")))
            model = _native.Model.load(key)
            _default_models[key] = model
        return model


def warn_unknown_words(texts: Iterable[str], model) -> list[str]:
    """Warns (SincWarning) about words of the texts that the model does not know; returns them."""
    unknown: list[str] = []
    for text in texts:
        words = model.unknown_words(text)
        if words:
            warnings.warn(SincWarning(f"text {text!r}: unknown words skipped: {', '.join(words)}"), stacklevel=3)
            unknown += [w for w in words if w not in unknown]
    return unknown


def check_seed(seed) -> int:
    """The seed as an int in [0, 2**64), else SincError naming it (the core's seeds are unsigned 64-bit)."""
    if isinstance(seed, bool) or not hasattr(seed, "__index__"):  # ints and numpy integers
        raise SincError(f"seed: must be an integer in [0, 2**64), got {seed!r}")
    seed = operator.index(seed)
    if not 0 <= seed < 2 ** 64:
        raise SincError(f"seed: must be in [0, 2**64), got {seed}")
    return seed


def check_temperature(temperature) -> float:
    """-1 (the model's default) for None, else the temperature if it is a number in [0, 10]."""
    if temperature is None:
        return -1.0
    try:
        t = float(temperature)
    except (TypeError, ValueError):
        raise SincError(f"temperature: must be a number in [0, 10] or None, got {temperature!r}") from None
    if not (0.0 <= t <= 10.0):  # NaN fails too
        raise SincError(f"temperature: must be in [0, 10] (None: the model's default), got {temperature!r}")
    return t


def warn_outside_repertoire(texts: Iterable[str], model) -> list[dict]:
    """Warns (SincWarning) about action texts with words that no action of the model's training
    data uses: the model cannot do them and makes the nearest action it knows instead. Returns
    one {'text', 'outside', 'nearest'} per such text."""
    found = []
    for text in texts:
        check = model.repertoire_check(text)
        if check["outside"]:
            found.append({"text": text, **check})
            warnings.warn(SincWarning(
                f"text {text!r}: {', '.join(repr(w) for w in check['outside'])} is outside the model's repertoire "
                f"(no training clip shows it); nearest actions it knows: {'; '.join(check['nearest'])}"), stacklevel=3)
    return found


def generate(actions: str | Iterable[str], seconds: float = 5.0, samples: int = 1, seed: int = 0,
             method: str = "sinc", model=None, mean: bool = False, foot_lock: bool = True,
             temperature: float | None = None, allow_unknown: bool = False,
             parts: Sequence[Parts] | None = None, path=None, waypoints=None, targets=None,
             keys=None, key_method: str = "latent") -> list[Motion]:
    """Motions doing several actions at the same time.

    actions: one text or several action texts ("walk in a circle", "wave with the right hand").
    method:  "sinc" (one joint text into the model), "compose" (each action alone, then
             composited by the labeler's body parts) or "single" (actions joined with "while").
    foot_lock: pin each foot where the model predicts ground contact (two-bone leg IK, blended
             in and out); False gives the model's raw output.
    temperature: scale of the sampling noise (None: the model's measured default,
             ``model.config["sample_temperature"]``; 0 = the latent mean).
    allow_unknown: an action with no word the model knows raises SincError unless this is True
             (then it gives a generic motion). Partly unknown text gives a SincWarning.
    parts:   method "compose": each action's body parts (a dict, a list of names or an action text
             per action) instead of the labeler's; the add-on's part toggles use this.
    path:    a ground path [[x, y], ...] (metres, Z up) walked from its first point to its last
             over the clip; waypoints: [{"time": s, "position": [x, y]}, ...] the pelvis passes at
             their times (sinc.control: root warping, then foot lock when foot_lock); targets:
             [{"joint": "right_wrist", "start": s, "end": s, "position": [x, y, z]}, ...] hands
             and feet held at world points (limb IK, after the path); keys: [{"time": s, "joints":
             [[x, y, z] x 22], "world": False}, ...] poses taken at times (before the targets).
    key_method: "latent" (clips up to LONG_CLIP_SECONDS, not "compose": the sample's latent is
             fitted to the keys through the decoder, so the body moves into them itself, then
             they are held exactly) or "blend" (only held: each joint's offset blended in and out).
    Returns ``samples`` motions at the model's frame rate; each has ``text``, ``unknown_words``
    (words that were skipped) and ``outside_repertoire`` (actions whose words no training clip
    shows, each with the nearest known actions; each also a SincWarning) attributes."""
    if isinstance(actions, str):
        actions = [actions]
    actions = [a for a in actions]
    if not actions or any(not isinstance(a, str) or not a.strip() for a in actions):
        raise SincError("actions: give at least one non-empty action text")
    if method not in METHODS:
        raise SincError(f"method: must be one of {', '.join(METHODS)}, got {method!r}")
    if model is None:
        model = load_model()
    part_names = []
    if parts is not None:
        if isinstance(parts, (str, dict)) or len(parts) != len(actions):
            raise SincError(f"parts: give one part set per action ({len(actions)})")
        part_names = [involved_parts(p) for p in parts]
    if path is not None and waypoints is not None:
        raise SincError("path and waypoints: give one of them")
    controlled = path is not None or waypoints is not None
    if controlled or keys is not None or targets is not None:
        from . import control
    if path is not None:  # checked before the model runs
        _native.validate_path(control._points(path))

    def run(lock: bool):
        return model.generate(actions, float(seconds), int(samples), check_seed(seed), method, bool(mean),
                              lock, check_temperature(temperature), bool(allow_unknown), part_names)

    # Keys in one window are fitted by the model itself (its latent, sinc.control.fit_key_poses),
    # then held exactly; longer clips and composed actions only get them held.
    key_fit = (keys is not None and key_method == "latent" and method != "compose"
               and float(seconds) <= _native.LONG_CLIP_SECONDS + 1e-9)
    if keys is not None and key_method not in ("latent", "blend"):
        raise SincError(f"key_method: must be 'latent' or 'blend', got {key_method!r}")
    if key_fit:
        joined = _native.join_actions(actions, "while" if method == "single" else "at_the_same_time") \
            if len(actions) > 1 else actions[0]
        frames = max(2, int(round(float(seconds) * model.fps)))
        fitted = control.fit_key_poses(model, joined, frames, keys, samples=int(samples), seed=check_seed(seed),
                                       temperature=check_temperature(temperature))
        motions = [_native.foot_lock(m, c) if foot_lock and c is not None and not controlled else m
                   for m, c in fitted]
    else:
        motions = run(bool(foot_lock) and not controlled)
    unknown = warn_unknown_words(actions, model)
    outside = warn_outside_repertoire(actions, model)
    text = _native.join_actions(actions, "at_the_same_time") if len(actions) > 1 else actions[0]
    for m in motions:
        m.text = text
    if controlled:
        # The warp moves the feet, so foot lock runs after it, with the contacts of the model's own
        # foot lock (read from the same samples locked, where planted feet stand still): contacts
        # read from the unlocked motion slip 2-4x more on jogs, and locking twice pops (docs/CONTROL.md).
        if not foot_lock:
            contacts = [None] * len(motions)
        elif key_fit:
            contacts = [c for _, c in fitted]
        else:
            contacts = [_native.foot_contact_labels(m) for m in run(True)]
        if path is not None:
            motions = [control.follow_path(m, path, foot_lock=foot_lock, contacts=c) for m, c in zip(motions, contacts)]
        else:
            motions = [control.follow_waypoints(m, waypoints, foot_lock=foot_lock, contacts=c)
                       for m, c in zip(motions, contacts)]
    if keys is not None:
        motions = [control.hold_key_poses(m, keys) for m in motions]
    if targets is not None:
        motions = [control.hold_targets(m, targets) for m in motions]
    for i, m in enumerate(motions):
        m.text = text
        m.sample = i
        m.unknown_words = unknown
        m.outside_repertoire = outside
    return motions


def reconstruct(motion: Motion, model=None) -> Motion:
    """The motion passed through the model's motion encoder (latent mean) and decoder, at the
    model's frame rate: what the model can represent of a real clip (a diagnostic for training)."""
    if model is None:
        model = load_model()
    if abs(motion.fps - model.fps) > 1e-6:
        motion = motion.resample(model.fps)
    z = model.encode_motion([motion])
    out = model.decode(z, motion.frames)[0]
    out.text = getattr(motion, "text", "")
    return out


def write_png_strip(motion: Motion, path: PathLike, frames: int = 8, cell: int = 160, title: str = "") -> None:
    """A PNG strip of the motion (stick figure, front and side views), without Blender."""
    _native.write_png_strip(motion, _fspath(path), frames, cell, title)


__all__ = [
    "Motion", "SincError", "SincWarning", "PART_NAMES", "JOINT_NAMES", "METHODS",
    "load", "load_npz", "load_bvh", "load_amc", "label_parts", "involved_parts", "PART_THRESHOLD", "compose",
    "load_model", "default_model_path", "generate", "reconstruct", "write_png_strip",
]
