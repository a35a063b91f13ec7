"""Puts a SINC motion on the user's own character: reads an armature's rest pose for
``sinc.retarget_to_rig`` (the native core solves it) and keys the result with the one bulk
writer. Also builds a mocap file's skeleton as an armature (``sinc.skeleton_rig``).
"""
from __future__ import annotations

import bpy
import numpy as np


def _parent_first(bones) -> list:
    order, seen = [], set()

    def visit(bone):
        if bone.name in seen:
            return
        if bone.parent is not None:
            visit(bone.parent)
        seen.add(bone.name)
        order.append(bone)
    for bone in bones:
        visit(bone)
    return order


def rig_of(obj) -> dict:
    """The armature object's bones at rest as a rig dict (armature space, parent-first)."""
    if obj is None or obj.type != 'ARMATURE':
        raise ValueError("retarget: the target must be an armature")
    bones = _parent_first(obj.data.bones)
    if not bones:
        raise ValueError(f"retarget: armature '{obj.name}' has no bones")
    index = {b.name: i for i, b in enumerate(bones)}
    world = obj.matrix_world.to_3x3()
    return {
        "names": [b.name for b in bones],
        "parents": [index[b.parent.name] if b.parent else -1 for b in bones],
        "heads": np.array([tuple(b.head_local) for b in bones], dtype=np.float64),
        "tails": np.array([tuple(b.tail_local) for b in bones], dtype=np.float64),
        "rests": np.array([[tuple(row) for row in b.matrix_local.to_3x3()] for b in bones], dtype=np.float64),
        "to_world": np.array([tuple(row) for row in world], dtype=np.float64),
    }


def keyed_bones(rig: dict, result: dict) -> tuple[list, list]:
    """The rig bones a retarget keys, root first (it carries the location): (indices, names)."""
    root = result["root_bone"]
    index = {name: i for i, name in enumerate(rig["names"])}
    mapped = [root] + [index[b] for b in result["bones"].values() if index[b] != root]
    return mapped, [rig["names"][i] for i in mapped]


def retarget_to_armature(context, source, target, overrides=None):
    """Keys the motion of SMPL armature `source` onto armature `target` (a new action, which
    the user can push to the NLA). Returns (action, result dict of sinc.retarget_to_rig).
    Nothing in the scene changes when it raises."""
    import sinc
    from . import armature, keyframes
    if not armature.is_smpl_armature(source):
        raise sinc.SincError("retarget: the source must be an SMPL armature made by SINC")
    if target is None or target == source:
        raise sinc.SincError("retarget: select the target armature as well as the SINC armature")
    fps = float(source.get("sinc_fps", context.scene.render.fps))
    motion = keyframes.read_motion(source, fps)
    rig = rig_of(target)
    result = sinc.retarget_to_rig(motion, rig, overrides, quality=False)  # measure() checks in Blender
    mapped, names = keyed_bones(rig, result)
    quaternions = result["quaternions"][:, mapped].astype(np.float32)
    for name in names:
        target.pose.bones[name].rotation_mode = 'QUATERNION'
    action = keyframes.write_channels(target, quaternions, result["root_location"].astype(np.float32), names,
                                      action_name=f"{target.name}_{source.get('sinc_text', source.name)}"[:63],
                                      frame_start=keyframes.first_frame(source))
    target["sinc_retarget_map"] = result["map"]
    return action, result


def add_skeleton_armature(context, path: str, frame: int = 0, name: str | None = None):
    """A mocap file's skeleton (.bvh, .asf, .amc) as a Z-up armature in its pose of `frame`."""
    import os
    import sinc
    rig = sinc.skeleton_rig(bpy.path.abspath(path), frame)
    world = np.asarray(rig["to_world"])
    heads, tails = rig["heads"] @ world.T, rig["tails"] @ world.T
    data = bpy.data.armatures.new(name or os.path.splitext(os.path.basename(path))[0])
    obj = bpy.data.objects.new(data.name, data)
    context.scene.collection.objects.link(obj)
    from . import armature
    with armature.edit_mode(context, obj):
        bones = []
        for i, bone_name in enumerate(rig["names"]):
            bone = data.edit_bones.new(bone_name)
            bone.head = tuple(float(v) for v in heads[i])
            tail = tails[i] if np.linalg.norm(tails[i] - heads[i]) > 1e-4 else heads[i] + (0.0, 0.0, 0.05)
            bone.tail = tuple(float(v) for v in tail)
            bones.append(bone)
        for i, p in enumerate(rig["parents"]):
            if p >= 0:
                bones[i].parent = bones[p]
    return obj


# SMPL joint -> the child whose direction is its bone (as the native retargeter's table).
DIRECTION_CHILD = {1: 4, 2: 5, 3: 6, 4: 7, 5: 8, 6: 9, 7: 10, 8: 11, 9: 12, 12: 15, 13: 16, 14: 17, 16: 18, 17: 19,
                   18: 20, 19: 21}
FOOT_JOINTS = (7, 8, 10, 11)
TORSO_JOINTS = (0, 3, 6, 9, 12, 15)  # they keep the rig's own carriage (rig_retarget.h)


def _evaluated_heads(context, obj) -> dict:
    ev = obj.evaluated_get(context.evaluated_depsgraph_get())
    return {b.name: np.array(ev.matrix_world @ b.head) for b in ev.pose.bones}


def measure(context, source, target, result: dict, frames) -> dict:
    """Blender's own evaluation of a retarget: degrees between the SMPL source's bone directions
    (turned by the rig's facing, as the retargeter turns the motion) and the target's mapped
    bones (all, and the arms' and legs' alone), and the lowest foot head of each (world z) per
    frame. result: sinc.retarget_to_rig's."""
    import sinc
    bones = result["bones"]
    a = np.radians(result["facing_deg"])
    facing = np.array([[np.cos(a), -np.sin(a), 0.0], [np.sin(a), np.cos(a), 0.0], [0.0, 0.0, 1.0]])
    names = sinc.JOINT_NAMES
    errors, limbs, feet = [], [], []
    scene = context.scene
    current = scene.frame_current
    try:
        for f in frames:
            scene.frame_set(f)
            src, dst = _evaluated_heads(context, source), _evaluated_heads(context, target)
            for j, c in DIRECTION_CHILD.items():
                if names[j] in bones and names[c] in bones:
                    u = facing @ (src[names[c]] - src[names[j]])
                    v = dst[bones[names[c]]] - dst[bones[names[j]]]
                    cos = float(np.dot(u, v) / (np.linalg.norm(u) * np.linalg.norm(v)))
                    errors.append(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0))))
                    if j not in TORSO_JOINTS:
                        limbs.append(errors[-1])
            mapped = [bones[names[j]] for j in FOOT_JOINTS if names[j] in bones]
            feet.append((min(src[names[j]][2] for j in FOOT_JOINTS), min(dst[b][2] for b in mapped)))
    finally:
        scene.frame_set(current)
    return {"angles_deg": np.array(errors), "limb_angles_deg": np.array(limbs), "lowest_feet": np.array(feet)}
