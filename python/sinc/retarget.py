"""Retargeting a SMPL motion onto any humanoid armature (Mixamo, Rigify, Unreal, CC_Base, HDM05,
Bandai-Namco, SMPL-X names). The native core does the work (native/include/sinc/rig_retarget.h);
this module only checks and forwards the rig arrays.

    rig = {"names": [...], "parents": [...], "heads": (B, 3), "tails": (B, 3),
           "rests": (B, 3, 3), "to_world": (3, 3)}      # armature space, bones parent-first
    r = sinc.retarget_to_rig(motion, rig)               # r["quaternions"] (T, B, 4), ...
"""
from __future__ import annotations

from typing import Mapping

import numpy as np

from . import _native
from ._native import Motion

RIG_KEYS = ("names", "parents", "heads", "tails", "rests")


def retarget_to_rig(motion: Motion, rig: Mapping, overrides: Mapping[str, str] | None = None,
                    quality: bool = True) -> dict:
    """Pose channels that make the armature `rig` perform `motion`.

    Returns {"map", "bones" (SMPL joint -> bone), "root_bone", "quaternions" (T, B, 4) pose
    rotations w, x, y, z in each bone's rest frame, "root_location" (T, 3) of the root bone (its
    rest frame, armature units), "scale", "facing_deg", "quality" (how closely the rig follows
    the SMPL motion, by forward kinematics of every frame; None when quality=False)}. Raises
    SincError naming the bones no map could find (pass them in `overrides`, SMPL joint name ->
    bone name)."""
    missing = [k for k in RIG_KEYS if k not in rig]
    if missing:
        raise _native.SincError(f"retarget_to_rig: rig lacks {', '.join(missing)}")
    to_world = np.asarray(rig.get("to_world", np.eye(3)), dtype=np.float64)
    return _native.retarget_to_rig(motion, list(rig["names"]), [int(p) for p in rig["parents"]],
                                   np.asarray(rig["heads"], np.float64), np.asarray(rig["tails"], np.float64),
                                   np.asarray(rig["rests"], np.float64), to_world, dict(overrides or {}),
                                   bool(quality))


def skeleton_rig(path, frame: int = 0) -> dict:
    """A mocap file's skeleton (.bvh, .asf, .amc) as a rig dict, in the pose of `frame`."""
    return _native.skeleton_rig(str(path), frame)


def closest_rig_map(names) -> tuple[str, list[str], list[str]]:
    """(map name, required SMPL joints it lacks, every joint it lacks) of the built-in map that
    misses the fewest required joints for these bone names: what a user must pick by hand."""
    best = None
    for name in _native.rig_map_names():
        required = _native.rig_map_missing(list(names), name, True)
        if best is None or len(required) < len(best[1]):
            best = (name, required, _native.rig_map_missing(list(names), name))
    return best


def rig_map_names() -> list[str]:
    """The built-in bone maps, e.g. ["mixamo", "rigify-deform", ...]."""
    return _native.rig_map_names()
