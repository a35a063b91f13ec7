"""Control in Blender: Empties as targets, and "Fill Between Keys" on a keyed SMPL armature."""
import importlib

import numpy as np
import pytest

from conftest import scene_snapshot

bpy = pytest.importorskip("bpy")
sinc = pytest.importorskip("sinc")


def _module(addon, name):
    return importlib.import_module(addon.__name__ + "." + name)


def test_keyed_empties_are_targets(addon, model_path):
    """An Empty named right_wrist, keyed at frames 21 and 61 (playhead at 1, 20 fps) 30 cm above
    where the standing body's right wrist hangs: the wrist holds its location from 1 to 3 s."""
    scene = bpy.context.scene
    scene.frame_set(1)
    s = scene.sinc
    s.character = 'ARMATURE'
    bpy.ops.sinc.action_add(text="stand still")
    s.seconds = 4.0
    assert bpy.ops.sinc.generate('EXEC_DEFAULT', True) == {'FINISHED'}
    free = next(o for o in bpy.data.objects if o.get("sinc_smpl"))
    scene.frame_set(21)
    hanging = free.matrix_world @ free.pose.bones["right_wrist"].head
    _module(addon, "armature").remove_objects([free])
    scene.frame_set(1)
    group = bpy.data.collections.new("holds")
    scene.collection.children.link(group)
    empty = bpy.data.objects.new("right_wrist.hold", None)
    group.objects.link(empty)
    empty.location = hanging + type(hanging)((0.0, 0.0, 0.3))
    for frame in (21, 61):
        empty.keyframe_insert("location", frame=frame)
    s.target_collection = group
    assert bpy.ops.sinc.generate('EXEC_DEFAULT', True) == {'FINISHED'}
    arm = next(o for o in bpy.data.objects if o.get("sinc_smpl"))
    assert tuple(arm.location) == (0.0, 0.0, 0.0)  # where the target is, not spaced out
    for frame in (21, 41, 61):
        scene.frame_set(frame)
        wrist = arm.matrix_world @ arm.pose.bones["right_wrist"].head
        assert (wrist - empty.location).length < 0.03, (frame, tuple(wrist))
    # An Empty that names no joint is a clear error and changes nothing.
    bad = bpy.data.objects.new("hand", None)
    group.objects.link(bad)
    bad.keyframe_insert("location", frame=5)
    before = scene_snapshot()
    with pytest.raises(RuntimeError, match="names no joint"):
        bpy.ops.sinc.generate('EXEC_DEFAULT', True)
    assert scene_snapshot() == before


def _generated_walk():
    """A 5 s "walk forward" on a new SMPL armature (the playhead at 1)."""
    scene = bpy.context.scene
    s = scene.sinc
    s.character = 'ARMATURE'
    bpy.ops.sinc.action_add(text="walk forward")
    s.seconds = 5.0
    scene.frame_set(1)
    assert bpy.ops.sinc.generate('EXEC_DEFAULT', True) == {'FINISHED'}
    return next(o for o in bpy.data.objects if o.get("sinc_smpl"))


def _check_fill(addon, obj, bones, atol):
    """Deletes obj's keys strictly between frames 30 and 60 and fills them (playhead at 40): keyed
    again on every frame, both keyed poses untouched (world bone heads within atol m), close to the
    walk they replace (measured 0.07 m on real walks), no pop, and walking the way it went."""
    scene = bpy.context.scene
    keyframes = _module(addon, "keyframes")

    def heads(frames):
        out = []
        for f in frames:
            scene.frame_set(f)
            out.append([list(obj.matrix_world @ obj.pose.bones[n].head) for n in bones])
        return np.array(out)

    original = heads(range(30, 61))
    for fc in keyframes.fcurves_of(obj):
        points = fc.keyframe_points
        for i in reversed(range(len(points))):
            if 30 < points[i].co[0] < 60:
                points.remove(points[i], fast=True)
        fc.update()
    for other in bpy.context.view_layer.objects:
        other.select_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    scene.frame_set(40)
    assert bpy.ops.sinc.fill_between_keys('EXEC_DEFAULT', True) == {'FINISHED'}
    root = next(fc for fc in keyframes.fcurves_of(obj)
                if fc.data_path == keyframes.quat_path(bones[0]) and fc.array_index == 0)
    assert sorted(int(k.co[0]) for k in root.keyframe_points if 30 <= k.co[0] <= 60) == list(range(30, 61))
    filled = heads(range(30, 61))
    np.testing.assert_allclose(filled[[0, -1]], original[[0, -1]], atol=atol)
    error = np.linalg.norm(filled - original, axis=-1).mean()
    assert error < 0.2, error
    acc = np.linalg.norm(np.diff(heads(range(26, 65)), 2, axis=0), axis=-1) * 20.0 ** 2
    assert acc.max() < 116.9, acc.max()
    travel = np.dot(filled[15, 0, :2] - filled[0, 0, :2], original[15, 0, :2] - original[0, 0, :2])
    assert travel > 0.3 ** 2  # it walks through the gap, the way the walk went


def test_fill_between_keys_keeps_both_poses(addon, model_path):
    """A generated walk with frames 31-59 deleted: Fill Between Keys keys them again from the
    poses at 30 and 60. Outside any two keys it is a clear error that changes nothing."""
    arm = _generated_walk()
    _check_fill(addon, arm, sinc.JOINT_NAMES[:22], atol=1e-5)
    bpy.context.scene.frame_set(200)
    before = scene_snapshot()
    with pytest.raises(RuntimeError, match="between two keyframes"):
        bpy.ops.sinc.fill_between_keys('EXEC_DEFAULT', True)
    assert scene_snapshot() == before


def test_fill_between_keys_on_a_retargeted_rig(addon, model_path):
    """The walk retargeted onto a Mixamo rig (A-pose, Y-up object, centimetres, 2 m to the side),
    filled on the rig through its bone map. A bone in Euler mode is a clear error that changes
    nothing."""
    from test_retarget import MIXAMO, _build_rig
    source = _generated_walk()
    rig = _build_rig(MIXAMO, prefix="mixamorig:")
    _module(addon, "retarget").retarget_to_armature(bpy.context, source, rig)
    _check_fill(addon, rig, ["mixamorig:" + n for n in MIXAMO], atol=1e-4)
    rig.pose.bones["mixamorig:LeftForeArm"].rotation_mode = 'XYZ'
    before = scene_snapshot()
    with pytest.raises(RuntimeError, match="rotates in XYZ Euler"):
        bpy.ops.sinc.fill_between_keys('EXEC_DEFAULT', True)
    assert scene_snapshot() == before
