"""Skinned characters: the shipped CC0 mannequin (Quaternius, models/characters/) or any glTF
skinned mesh converted with ``sinc-character``, and a SINC motion on it. The native core reads
the file, retargets and skins (native/include/sinc/character.h); this module forwards.

    c = sinc.load_character()                  # rig arrays + mesh + skin weights, Z up, metres
    p = sinc.pose_character(motion)            # p["heads"] (T, B, 3) bone heads in the world
    p = sinc.pose_character(motion, vertices=True)   # + p["vertices"] (T, V, 3), skinned
    sinc.write_gltf(motion, "walk.glb")        # the mannequin performing it, for web and engines
"""
from __future__ import annotations

from os import PathLike

from . import _native
from ._native import Motion


def default_character_path() -> str:
    """The shipped mannequin's file."""
    return _native.default_character_path()


def load_character(path: str | PathLike | None = None) -> dict:
    """A character file as arrays (see ``_native.load_character``); None: the mannequin."""
    return _native.load_character(str(path) if path else "")


def pose_character(motion: Motion, path: str | PathLike | None = None, vertices: bool = False) -> dict:
    """The motion retargeted onto the character: pose channels (quaternions, root_location, as
    ``retarget_to_rig``), quality, the world heads of every bone per frame, the SMPL joints, and
    with ``vertices`` the skinned mesh per frame."""
    return _native.pose_character(motion, str(path) if path else "", bool(vertices))


def write_gltf(motion: Motion, path: str | PathLike, character: str | PathLike | None = None,
               animation: str = "SINC") -> None:
    """The motion on the character (None: the mannequin) as one glTF 2.0 file: .glb, or .gltf
    with its buffer embedded; a skinned mesh with its joints and one animation, Y up."""
    _native.write_character_gltf(motion, str(path), str(character) if character else "", animation)
