"""Spatial control: a motion along a ground path or through waypoints, hands and feet held at
points (issue "Control").

The native core lays the motion along the path (``native/include/sinc/control.h``: root warping,
the baseline); this module checks the request, keeps the speed feasible and plants the feet the
warp moved (foot lock with contacts read from the motion before the warp).

    walk = sinc.generate(["walk forward"], seconds=8, path=[[0, 0], [3, 0], [3, 3]])[0]
    sinc.path_fit(walk, [[0, 0], [3, 0], [3, 3]])   # {'mean_m': ..., 'max_m': ..., 'end_m': ...}
"""
from __future__ import annotations

import warnings
from typing import Iterable, Mapping, Sequence

import numpy as np

from . import _native
from ._native import Motion, SincError

# A path this many times longer than the distance the motion itself covers is cut there: faster
# than that the legs no longer match the travel (the closest feasible motion, with a warning).
MAX_SPEED_RATIO = 1.5


def _points(path, what: str = "path") -> np.ndarray:
    try:
        p = np.asarray(path, dtype=np.float64)
    except (TypeError, ValueError):
        raise SincError(f"{what}: expected a list of [x, y] points in metres") from None
    if p.ndim != 2 or p.shape[1] != 2:
        raise SincError(f"{what}: expected a list of [x, y] points in metres, got shape {p.shape}")
    return p


def _cut(path: np.ndarray, length: float) -> np.ndarray:
    """The first `length` metres of a polyline."""
    seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
    out, walked = [path[0]], 0.0
    for i, d in enumerate(seg):
        if walked + d >= length:
            out.append(path[i] + (path[i + 1] - path[i]) * (length - walked) / d)
            return np.array(out)
        out.append(path[i + 1])
        walked += d
    return np.array(out)


def path_fit(motion: Motion, path) -> dict:
    """How far the pelvis' ground track is from the path: mean_m, max_m, end_m."""
    return _native.path_fit(motion, _points(path))


def follow_path(motion: Motion, path, foot_lock: bool = True, contacts=None) -> Motion:
    """The motion laid along `path` ([[x, y], ...] metres, the output's world, Z up), from its
    first point to its last over the clip. A path more than MAX_SPEED_RATIO times longer than the
    distance the motion covers is followed only that far (a SincWarning says so). foot_lock
    plants the feet (contacts: (T, 4) labels, default read from the motion itself)."""
    p = _points(path)
    if contacts is None and foot_lock:
        contacts = _native.foot_contact_labels(motion)
    out, info = _native.follow_path(motion, p)
    if np.isfinite(info["speed_ratio"]) and info["speed_ratio"] > MAX_SPEED_RATIO:
        feasible = MAX_SPEED_RATIO * info["track_m"]
        warnings.warn(SincWarning(
            f"path: {info['path_m']:.2f} m in {motion.frames / motion.fps:.2f} s is {info['speed_ratio']:.1f} times "
            f"the {info['track_m']:.2f} m '{getattr(motion, 'text', 'the motion')}' covers; followed for "
            f"{feasible:.2f} m (give more seconds or a faster action to reach its end)"), stacklevel=2)
        out, info = _native.follow_path(motion, _cut(p, feasible))
    if foot_lock:
        out = _native.foot_lock(out, contacts)
    out.path_info = info
    return out


def follow_waypoints(motion: Motion, waypoints: Sequence[Mapping], foot_lock: bool = True, contacts=None) -> Motion:
    """The motion through ground waypoints [{"time": s, "position": [x, y]}, ...]: the pelvis at
    each at its time."""
    if isinstance(waypoints, Mapping) or not isinstance(waypoints, Iterable):
        raise SincError('waypoints: expected a list of {"time": s, "position": [x, y]}')
    times, positions = [], []
    for i, w in enumerate(waypoints):
        if not isinstance(w, Mapping) or "time" not in w or "position" not in w:
            raise SincError(f'waypoints: waypoint {i} needs "time" and "position"')
        times.append(float(w["time"]))
        positions.append(w["position"])
    if contacts is None and foot_lock:
        contacts = _native.foot_contact_labels(motion)
    out = _native.follow_waypoints(motion, np.asarray(times, dtype=np.float64),
                                   _points(positions, "waypoints") if positions else np.zeros((0, 2)))
    return _native.foot_lock(out, contacts) if foot_lock else out


# A target missed by more than this (out of the limb's reach) gets a warning.
TARGET_TOLERANCE = 0.03


def hold_targets(motion: Motion, targets: Sequence[Mapping]) -> Motion:
    """Hands and feet held at world points: [{"joint": "right_wrist", "start": s, "end": s,
    "position": [x, y, z]}, ...] (joints: left_wrist, right_wrist, left_ankle, right_ankle).
    A point out of the limb's reach is approached as far as it goes, with a SincWarning."""
    if isinstance(targets, Mapping) or not isinstance(targets, Iterable):
        raise SincError('targets: expected a list of {"joint", "start", "end", "position"}')
    names = list(_native.joint_names())
    joints, starts, ends, points = [], [], [], []
    for i, g in enumerate(targets):
        if not isinstance(g, Mapping) or not {"joint", "start", "end", "position"} <= set(g):
            raise SincError(f'targets: target {i} needs "joint", "start", "end" and "position"')
        if g["joint"] not in names:
            raise SincError(f"targets: target {i}: unknown joint {g['joint']!r} (left_wrist, right_wrist, "
                            "left_ankle, right_ankle)")
        joints.append(names.index(g["joint"]))
        starts.append(float(g["start"]))
        ends.append(float(g["end"]))
        points.append(g["position"])
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3) if points else np.zeros((0, 3))
    out, miss = _native.hold_targets(motion, joints, np.asarray(starts), np.asarray(ends), p)
    for g, d in zip(targets, miss):
        if d > TARGET_TOLERANCE:
            warnings.warn(SincWarning(f"targets: {g['joint']} misses {list(g['position'])} by {d:.2f} m "
                                      f"(out of reach from {g['start']} to {g['end']} s)"), stacklevel=2)
    out.target_miss = list(miss)
    return out


def hold_key_poses(motion: Motion, keys: Sequence[Mapping], blend_seconds: float = 0.5) -> Motion:
    """Poses the body takes at times: [{"time": s, "joints": [[x, y, z] x 22], "world": False}, ...]
    (SMPL body joints, the output's axes; unless "world", only their offsets from the pelvis
    count). Each key's rotations are slerped in over blend_seconds before and out after."""
    if isinstance(keys, Mapping) or not isinstance(keys, Iterable):
        raise SincError('keys: expected a list of {"time": s, "joints": [[x, y, z] x 22]}')
    times, joints, world = [], [], []
    for i, k in enumerate(keys):
        if not isinstance(k, Mapping) or "time" not in k or "joints" not in k:
            raise SincError(f'keys: key {i} needs "time" and "joints"')
        j = np.asarray(k["joints"], dtype=np.float64)
        if j.ndim != 2 or j.shape != (22, 3):
            raise SincError(f"keys: key {i} has joints of shape {j.shape}, needs (22, 3) (SMPL body joints)")
        times.append(float(k["time"]))
        joints.append(j)
        world.append(bool(k.get("world", False)))
    out, error = _native.hold_key_poses(motion, np.asarray(times), np.asarray(joints).reshape(-1, 22, 3), world,
                                        float(blend_seconds))
    out.key_error = list(error)
    return out


from .api import SincWarning  # noqa: E402 - api imports this module's functions lazily
