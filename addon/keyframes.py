"""The one bulk keyframe writer (and its reader): motion channels <-> armature fcurves.

Every value comes from ``sinc.armature_channels`` (the native side does the rotation maths
and keeps quaternions sign-continuous); here they are only copied into fcurves with
``keyframe_points.add(n)`` + ``foreach_set('co', ...)``, never ``keyframe_insert``.
Blender 4.4+ keeps fcurves in slotted actions (slot -> layer -> keyframe strip ->
channelbag); older versions keep them on the action.
"""
from __future__ import annotations

import bpy
import numpy as np

SLOTTED_ACTIONS = bpy.app.version >= (4, 4, 0)
_LINEAR = 1  # Keyframe.interpolation enum value of 'LINEAR' (samples every frame: no overshoot)


def quat_path(bone: str) -> str:
    return f'pose.bones["{bone}"].rotation_quaternion'


def location_path(bone: str) -> str:
    return f'pose.bones["{bone}"].location'


def _new_fcurve_factory(action, obj):
    """A function (data_path, index, group) -> FCurve for this Blender version."""
    if not SLOTTED_ACTIONS:
        obj.animation_data.action = action
        return lambda path, index, group: action.fcurves.new(path, index=index, action_group=group)
    slot = action.slots.new(id_type='OBJECT', name=obj.name)
    layer = action.layers.new("Layer")
    strip = layer.strips.new(type='KEYFRAME')
    channelbag = strip.channelbag(slot, ensure=True)
    obj.animation_data.action = action
    obj.animation_data.action_slot = slot

    groups = {}

    def new(path, index, group):
        # channelbag.fcurves.new has no group argument (4.4, 4.5): groups are made on the
        # channelbag and assigned to the fcurve.
        fc = channelbag.fcurves.new(path, index=index)
        if group not in groups:
            groups[group] = channelbag.groups.new(group)
        fc.group = groups[group]
        return fc
    return new


def fcurves_of(obj):
    """The fcurves that animate obj (for the reader), on any Blender version."""
    ad = obj.animation_data
    if ad is None or ad.action is None:
        return None
    action = ad.action
    if not SLOTTED_ACTIONS:
        return action.fcurves
    from bpy_extras import anim_utils
    channelbag = anim_utils.action_get_channelbag_for_slot(action, ad.action_slot)
    return None if channelbag is None else channelbag.fcurves


def keyed_frames(obj) -> list:
    """The sorted frames at which any of obj's fcurves has a key (empty without animation)."""
    fcurves = fcurves_of(obj)
    return sorted({k.co[0] for fc in fcurves for k in fc.keyframe_points}) if fcurves else []


def _write_curve(new_fcurve, path, index, group, co):
    fc = new_fcurve(path, index, group)
    fc.keyframe_points.add(len(co) // 2)
    fc.keyframe_points.foreach_set("co", co)
    fc.keyframe_points.foreach_set("interpolation", np.full(len(co) // 2, _LINEAR, dtype=np.int32))
    fc.update()
    return fc


def write_channels(obj, quaternions: np.ndarray, root_location: np.ndarray, bone_names, *,
                   action_name: str | None = None, frame_start: int = 1):
    """Writes (T, B, 4) quaternions and (T, 3) root locations as one new action on obj."""
    frames = quaternions.shape[0]
    action = bpy.data.actions.new(action_name or f"{obj.name}Action")
    if obj.animation_data is None:
        obj.animation_data_create()
    new_fcurve = _new_fcurve_factory(action, obj)
    co = np.empty((frames, 2), dtype=np.float32)
    co[:, 0] = np.arange(frame_start, frame_start + frames, dtype=np.float32)
    for b, bone in enumerate(bone_names):
        for i in range(4):
            co[:, 1] = quaternions[:, b, i]
            _write_curve(new_fcurve, quat_path(bone), i, bone, co.ravel())
    root = bone_names[0]
    for i in range(3):
        co[:, 1] = root_location[:, i]
        _write_curve(new_fcurve, location_path(root), i, root, co.ravel())
    return action


def write_motion(obj, motion, *, action_name: str | None = None, frame_start: int = 1):
    """Keys a sinc.Motion onto an SMPL armature object (bones named as sinc.JOINT_NAMES)."""
    import sinc
    quaternions, root_location = sinc.armature_channels(motion)
    return write_channels(obj, quaternions, root_location, sinc.JOINT_NAMES,
                          action_name=action_name, frame_start=frame_start)


def key_frames_between(obj, quaternions: np.ndarray, root_location: np.ndarray, bone_names, a: int, b: int):
    """Keys frames a+1 .. b-1 of obj's action from (b - a + 1, B, 4) quaternions and root locations
    whose first row is frame a: keys already there are replaced, the keys at a and b and every
    other channel stay. Quaternions take the sign nearest the previous frame's (no flip)."""
    fcurves = fcurves_of(obj)
    if fcurves is None:
        raise ValueError(f"'{obj.name}' has no animation to fill")
    by_key = {(fc.data_path, fc.array_index): fc for fc in fcurves}
    n = min(b - a + 1, quaternions.shape[0])
    q = np.array(quaternions[:n], dtype=np.float64)
    for k in range(1, n):
        flip = (q[k] * q[k - 1]).sum(-1) < 0
        q[k][flip] *= -1
    channels = [(quat_path(bone), i, q[:, j, i], bone) for j, bone in enumerate(bone_names) for i in range(4)]
    channels += [(location_path(bone_names[0]), i, root_location[:n, i], bone_names[0]) for i in range(3)]
    for path, index, values, group in channels:
        fc = by_key.get((path, index))
        if fc is None:
            if SLOTTED_ACTIONS:  # a channel the armature never keyed, in a layered action
                raise ValueError(f"'{obj.name}' has no keys on {path}[{index}]; key all its bones first")
            fc = obj.animation_data.action.fcurves.new(path, index=index, action_group=group)
        points = fc.keyframe_points
        for i in reversed(range(len(points))):  # from the end: removing shifts the later keys' indices
            if a < points[i].co[0] < b:
                points.remove(points[i], fast=True)
        for k in range(1, n - 1):
            fc.keyframe_points.insert(a + k, float(values[k]), options={'FAST'})
        fc.update()


def _curve_values(fc, frames: int) -> np.ndarray:
    n = len(fc.keyframe_points)
    co = np.empty(n * 2, dtype=np.float32)
    fc.keyframe_points.foreach_get("co", co)
    values = co[1::2]
    if n != frames:
        raise ValueError(f"fcurve {fc.data_path}[{fc.array_index}] has {n} keys, expected {frames} (one per frame)")
    return values


def read_motion(obj, fps: float):
    """The sinc.Motion keyed on an SMPL armature (one key per frame, as write_motion writes).

    Raises ValueError when the armature lacks the channels."""
    import sinc
    fcurves = fcurves_of(obj)
    if fcurves is None:
        raise ValueError(f"'{obj.name}' has no animation to read")
    by_key = {(fc.data_path, fc.array_index): fc for fc in fcurves}
    first = by_key.get((quat_path(sinc.JOINT_NAMES[0]), 0))
    if first is None:
        raise ValueError(f"'{obj.name}' has no keyed SMPL pelvis rotation")
    frames = len(first.keyframe_points)
    quaternions = np.zeros((frames, len(sinc.JOINT_NAMES), 4), dtype=np.float32)
    quaternions[:, :, 0] = 1.0
    for b, bone in enumerate(sinc.JOINT_NAMES):
        for i in range(4):
            fc = by_key.get((quat_path(bone), i))
            if fc is not None:
                quaternions[:, b, i] = _curve_values(fc, frames)
    root_location = np.zeros((frames, 3), dtype=np.float32)
    for i in range(3):
        fc = by_key.get((location_path(sinc.JOINT_NAMES[0]), i))
        if fc is not None:
            root_location[:, i] = _curve_values(fc, frames)
    return sinc.motion_from_armature_channels(quaternions, root_location, fps, 24)


def scene_rate(scene) -> float:
    """The scene's frame rate (fractional rates such as 29.97 through fps_base)."""
    return scene.render.fps / scene.render.fps_base


def at_rate(motion, fps: float):
    """The motion at `fps` with as many frames as its length asks (frames / fps seconds, so 5 s
    at 24 fps is 120 frames): frame k is the pose at k / fps, the last pose held past the end."""
    import sinc
    if abs(motion.fps - fps) < 1e-9:
        return motion
    out = motion.resample(fps)
    want = max(1, int(round(motion.frames * fps / motion.fps)))
    if out.frames > want:
        return out.slice(0, want)
    if out.frames < want:
        extra = want - out.frames
        poses, trans = np.asarray(out.poses), np.asarray(out.trans)
        out = sinc.Motion(np.concatenate([poses, np.repeat(poses[-1:], extra, axis=0)]),
                          np.concatenate([trans, np.repeat(trans[-1:], extra, axis=0)]), fps)
    return out


def first_frame(obj) -> int:
    """The frame of an SMPL armature's first key (where its motion starts)."""
    import sinc
    fcurves = fcurves_of(obj)
    fc = None if fcurves is None else next((f for f in fcurves if f.data_path == quat_path(sinc.JOINT_NAMES[0])), None)
    return int(round(fc.keyframe_points[0].co[0])) if fc is not None and len(fc.keyframe_points) else 1


def set_scene_timing(scene, fps: float, frames: int, frame_start: int = 1) -> None:
    """Scene fps (non-integer rates through fps_base) and frame range for a motion."""
    rate = max(1, round(fps))
    scene.render.fps = rate
    scene.render.fps_base = rate / fps
    scene.frame_start = frame_start
    scene.frame_end = frame_start + frames - 1
