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
    """The motion through ground waypoints [{"time": s, "position": [x, y], "facing": degrees}, ...]:
    the pelvis at each at its time; with "facing" (optional; counter-clockwise from +X) the body
    faces that way at its time."""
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
    facings = [(float(w["time"]), w["facing"], i) for i, w in enumerate(waypoints) if w.get("facing") is not None]
    if facings:
        out = _faced(out, facings)
    return _native.foot_lock(out, contacts) if foot_lock else out


# A waypoint's facing is turned in over this long before its time and out after.
FACING_BLEND_SECONDS = 0.5


def rotation_about_z(yaw: float) -> np.ndarray:
    """The 3x3 rotation by yaw (radians) about the world Z axis."""
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def turned_in_place(motion: Motion, yaw) -> Motion:
    """The motion with each frame's body turned by yaw[t] (radians) about the vertical through its
    pelvis (the pelvis stays where it is)."""
    out = motion.copy()
    poses = np.asarray(out.poses, dtype=np.float64).reshape(out.frames, -1, 3).copy()
    for t, a in enumerate(np.asarray(yaw, dtype=np.float64)):
        if a == 0.0:
            continue
        w, x, y, z = _native.axis_angle_to_quat(poses[t, 0])
        c, d = np.cos(a / 2), np.sin(a / 2)  # (c, 0, 0, d) * q
        q = np.array([c * w - d * z, c * x - d * y, c * y + d * x, c * z + d * w])
        poses[t, 0] = _native.quat_to_axis_angle(q / np.linalg.norm(q))
    out.poses = poses.reshape(out.frames, -1)
    return out


def _faced(motion: Motion, facings) -> Motion:
    """Waypoint facings [(time s, degrees, index)]: the body turned to face each (degrees
    counter-clockwise from the output's +X, as sinc.facing_headings) at its time, blended in and
    out over FACING_BLEND_SECONDS; the pelvis' track stays."""
    heading = _native.facing_headings(motion)
    t = np.arange(motion.frames) / motion.fps
    yaw = np.zeros(motion.frames)
    for time, degrees, i in facings:
        try:
            want = np.radians(float(degrees))
        except (TypeError, ValueError):
            raise SincError(f"waypoints: waypoint {i}'s facing must be a number of degrees, got {degrees!r}") from None
        if not np.isfinite(want):
            raise SincError(f"waypoints: waypoint {i}'s facing is not a finite number")
        f = min(int(round(time * motion.fps)), motion.frames - 1)
        delta = (want - heading[f] + np.pi) % (2 * np.pi) - np.pi
        x = np.clip(1.0 - np.abs(t - time) / FACING_BLEND_SECONDS, 0.0, 1.0)
        yaw += delta * x * x * (3 - 2 * x)  # smoothstep, as sinc/easing.h
    return turned_in_place(motion, yaw)


# A target missed by more than this (out of the limb's reach) gets a warning.
TARGET_TOLERANCE = 0.03


def hold_targets(motion: Motion, targets: Sequence[Mapping]) -> Motion:
    """Hands and feet held at world points: [{"joint": "right_wrist", "start": s, "end": s,
    "position": [x, y, z]}, ...] (joints: left_wrist, right_wrist, left_ankle, right_ankle through
    their limbs; head through the spine).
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
                            "left_ankle, right_ankle, head)")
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


def _parse_keys(keys: Sequence[Mapping]):
    """(times, joints (K, 22, 3), world flags) of key poses, or a SincError naming the bad key."""
    if isinstance(keys, Mapping) or not isinstance(keys, Iterable):
        raise SincError('keys: expected a list of {"time": s, "joints": [[x, y, z] x 22]}')
    times, joints, world = [], [], []
    for i, k in enumerate(keys):
        if not isinstance(k, Mapping) or "time" not in k or "joints" not in k:
            raise SincError(f'keys: key {i} needs "time" and "joints"')
        try:
            j = np.asarray(k["joints"], dtype=np.float64)
        except (TypeError, ValueError):
            raise SincError(f"keys: key {i}'s joints are not numbers") from None
        if j.ndim != 2 or j.shape != (22, 3):
            raise SincError(f"keys: key {i} has joints of shape {j.shape}, needs (22, 3) (SMPL body joints)")
        if not np.isfinite(j).all():
            raise SincError(f"keys: key {i} has a non-finite joint position")
        times.append(float(k["time"]))
        joints.append(j)
        world.append(bool(k.get("world", False)))
    return np.asarray(times), np.asarray(joints).reshape(-1, 22, 3), world


def hold_key_poses(motion: Motion, keys: Sequence[Mapping], blend_seconds: float = 0.5) -> Motion:
    """Poses the body takes at times: [{"time": s, "joints": [[x, y, z] x 22], "world": False}, ...]
    (SMPL body joints, the output's axes; unless "world", only their offsets from the pelvis
    count). Each joint's offset from the key's rotation at the key's frame is blended in over
    blend_seconds before and out after."""
    times, joints, world = _parse_keys(keys)
    out, error = _native.hold_key_poses(motion, times, joints, world, float(blend_seconds))
    out.key_error = list(error)
    return out


# Latent fitting of key poses (sinc/latent_fit.h): Adam steps on z, step size, pull towards the
# sampled z. Chosen on the walk, run and wave in-betweens of scripts/inbetween.py (docs/CONTROL.md).
KEY_FIT_ITERATIONS, KEY_FIT_LEARNING_RATE, KEY_FIT_PRIOR_WEIGHT = 100, 0.05, 0.1


def _facing(joints: np.ndarray) -> float:
    """The facing (radians) of one pose's 22 joints: up x (right - left) over hips and shoulders,
    as sinc.facing_headings."""
    right = joints[2] - joints[1] + joints[17] - joints[16]
    f = np.cross([0.0, 0.0, 1.0], right)
    return float(np.arctan2(f[1], f[0]))


def placed(motion: Motion, yaw: float, offset) -> Motion:
    """The motion turned by yaw (radians) about the world Z axis through the origin, then moved by
    offset (x, y, z)."""
    out = turned_in_place(motion, np.full(motion.frames, float(yaw)))
    out.trans = np.asarray(motion.trans, dtype=np.float64) @ rotation_about_z(yaw).T + np.asarray(offset, dtype=np.float64)
    return out


def fit_key_poses(model, text: str, frames: int, keys: Sequence[Mapping], samples: int = 1, seed: int = 0,
                  temperature: float = -1.0):
    """Samples of `text` whose latents are fitted to the key poses through the decoder
    (sinc/latent_fit.h): the body walks or runs into each key by itself, the keys' exact hit left
    to hold_key_poses. World keys place the motion: it is turned and moved so its pelvis starts
    where the first world key's pose puts it. Returns [(motion, contacts (frames, 4))] (no foot
    lock; contacts are the model's own, 0/1)."""
    times, joints, world = _parse_keys(keys)
    fps = model.fps
    for i, t in enumerate(times):
        if not (-1e-9 <= t <= frames / fps + 1e-9):
            raise SincError(f"keys: key {i} at {t} s is outside the clip (0 to {frames / fps:.2f} s)")
    at = np.clip(np.round(times * fps).astype(int), 0, frames - 1)
    z0s = model.sample_latents(text, frames, samples, seed, False, temperature)
    out = []
    for z0 in z0s:
        m0 = model.decode(z0[None], frames)[0]
        yaw, offset = 0.0, np.zeros(3)
        if any(world):
            k = world.index(True)  # the motion turned and moved onto the first world key
            j0 = m0.joints(22)[at[k]]
            yaw = _facing(joints[k]) - _facing(j0)
            rot = rotation_about_z(yaw)
            offset = joints[k][0] - rot @ j0[0]
            offset[2] = 0.0
        else:
            rot = np.eye(3)
        # Constraints in the decoded motion's own frame: world keys moved back, others as pelvis offsets.
        local = [((j - offset) @ rot) if w else ((j - j[0]) @ rot) for j, w in zip(joints, world)]
        fit = _native.fit_latent(
            model, z0, frames, joint_frames=np.repeat(at, 22).astype(np.int32),
            joint_index=np.tile(np.arange(22, dtype=np.int32), len(at)),
            joint_positions=np.concatenate(local) if local else np.zeros((0, 3)),
            joint_root_relative=np.repeat(np.logical_not(world), 22), joint_weights=np.ones(22 * len(at)),
            iterations=KEY_FIT_ITERATIONS, learning_rate=KEY_FIT_LEARNING_RATE, prior_weight=KEY_FIT_PRIOR_WEIGHT)
        motion = placed(fit["motion"], yaw, offset) if any(world) else fit["motion"]
        contacts = (np.asarray(fit["contacts"]) > 0.5).astype(np.float32) if len(fit["contacts"]) else None
        out.append((motion, contacts))
    return out


from .api import SincWarning  # noqa: E402 - api imports this module's functions lazily
