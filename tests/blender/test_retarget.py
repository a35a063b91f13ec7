"""Retargeting onto the user's own armature, measured with Blender's own pose evaluation: rigs
the tests build with Mixamo and Rigify names in other rest poses (A-pose, rolls, Y-up object,
centimetres), and the real CMU CC_Base and HDM05 skeletons built as armatures by our importer.
Bone directions of the keyed target against the SMPL source (target < 3 degrees) and feet."""
import glob
import importlib
import math
import os

import numpy as np
import pytest
from conftest import bpy, data_cache, scene_snapshot

import sinc

MIXAMO = ["Hips", "LeftUpLeg", "RightUpLeg", "Spine", "LeftLeg", "RightLeg", "Spine1", "LeftFoot", "RightFoot",
          "Spine2", "LeftToeBase", "RightToeBase", "Neck", "LeftShoulder", "RightShoulder", "Head", "LeftArm",
          "RightArm", "LeftForeArm", "RightForeArm", "LeftHand", "RightHand"]
RIGIFY = ["DEF-spine", "DEF-thigh.L", "DEF-thigh.R", "DEF-spine.001", "DEF-shin.L", "DEF-shin.R", "DEF-spine.002",
          "DEF-foot.L", "DEF-foot.R", "DEF-spine.003", "DEF-toe.L", "DEF-toe.R", "DEF-spine.004", "DEF-shoulder.L",
          "DEF-shoulder.R", "DEF-spine.006", "DEF-upper_arm.L", "DEF-upper_arm.R", "DEF-forearm.L",
          "DEF-forearm.R", "DEF-hand.L", "DEF-hand.R"]
def _module(addon, name):
    return importlib.import_module(addon.__name__ + "." + name)


def _source(addon, bvh):
    return _module(addon, "operators").import_to_scene(bpy.context, bvh, fps=20, with_mesh=False)


def _build_rig(names, *, prefix="", a_pose=True, y_up=True, centimetres=True, extra=()):
    """SMPL's proportions under other conventions: arms lowered 40 degrees, a roll on every
    bone, an armature Y up in its own space (object rotated 90 degrees about X, as FBX rigs
    import), in centimetres (object scale 0.01). `extra` adds unmapped bones (name, parent)."""
    heads = sinc.armature_rest_heads()[:22].copy()       # Z up, metres, facing -Y
    heads[:, 2] -= heads[:, 2].min()                      # standing on the floor, as characters do
    if a_pose:
        for side, shoulder in ((1, 16), (-1, 17)):
            c, s = math.cos(0.7), math.sin(0.7)
            for j in (shoulder + 2, shoulder + 4):
                d = heads[j] - heads[shoulder]           # along +-X: turn it down about Y
                heads[j] = heads[shoulder] + np.array([c * d[0], d[1], -side * s * d[0]])
    scale = 100.0 if centimetres else 1.0
    to_rig = (lambda p: scale * np.array([p[0], p[2], -p[1]])) if y_up else (lambda p: scale * p)
    data = bpy.data.armatures.new("Character")
    obj = bpy.data.objects.new("Character", data)
    bpy.context.scene.collection.objects.link(obj)
    if y_up:
        obj.rotation_euler = (math.pi / 2, 0, 0)
    if centimetres:
        obj.scale = (0.01, 0.01, 0.01)
    obj.location = (2.0, 0.0, 0.0)
    bpy.context.view_layer.objects.active = obj
    bpy.ops.object.mode_set(mode='EDIT')
    parents = sinc.joint_parents()
    bones = []
    for j, name in enumerate(names):
        b = data.edit_bones.new(prefix + name)
        b.head = tuple(to_rig(heads[j]))
        child = next((c for c in range(j + 1, 22) if parents[c] == j), None)
        tail = heads[child] if child is not None else heads[j] + (heads[j] - heads[parents[j]]) * 0.3
        b.tail = tuple(to_rig(tail))
        b.roll = 0.37 * j
        bones.append(b)
    for j in range(1, 22):
        bones[j].parent = bones[parents[j]]
    for name, parent in extra:
        b = data.edit_bones.new(prefix + name)
        p = data.edit_bones[prefix + parent]
        b.head, b.tail, b.parent = p.head, p.head + (p.tail - p.head) * 0.5, p
    bpy.ops.object.mode_set(mode='OBJECT')
    return obj


def _direction_errors(addon, source, target, result, frames):
    return _module(addon, "retarget").measure(bpy.context, source, target, result, frames)["angles_deg"]


@pytest.mark.parametrize("names,prefix,expected", [(MIXAMO, "mixamorig:", "mixamo"), (RIGIFY, "", "rigify-deform")])
def test_retarget_to_built_rig_matches_bone_directions(addon, bandai_bvh, names, prefix, expected):
    source = _source(addon, bandai_bvh)
    target = _build_rig(names, prefix=prefix, extra=[("LeftForeArmTwist" if prefix else "DEF-forearm.L.001",
                                                      names[18])])
    action, result = _module(addon, "retarget").retarget_to_armature(bpy.context, source, target)
    assert result["map"] == expected
    assert target.animation_data.action == action
    assert abs(result["scale"] - 1.0) < 1e-3 and abs(result["facing_deg"]) < 0.5
    frames = range(1, 120, 9)
    m = _module(addon, "retarget").measure(bpy.context, source, target, result, frames)
    errors = m["angles_deg"]
    assert len(errors) > 100
    assert errors.mean() < 3.0 and np.percentile(errors, 99) < 5.0, (errors.mean(), errors.max())
    # The feet stay on the floor: the lowest foot head tracks the SMPL source's (same size).
    low_src, low_dst = m["lowest_feet"].T
    assert np.abs(low_dst - low_src).max() < 0.03, np.abs(low_dst - low_src).max()


def test_real_cc_base_and_hdm05_skeletons_as_armatures(addon, bandai_bvh):
    cmu = os.path.join(data_cache(), "cmu-subset", "cmu", "subjects", "007", "007_03.bvh")
    asf = sorted(glob.glob(os.path.join(data_cache(), "hdm05-subset", "hdm05", "*", "*", "HDM_mm.asf")))
    if not os.path.isfile(cmu) or not asf:
        pytest.skip("CMU / HDM05 subsets not unpacked")
    rt = _module(addon, "retarget")
    source = _source(addon, bandai_bvh)
    for path, expected in ((cmu, "cc-base"), (asf[0], "hdm05-asf")):
        target = rt.add_skeleton_armature(bpy.context, path)
        target.location = (3.0, 0.0, 0.0)
        _, result = rt.retarget_to_armature(bpy.context, source, target)
        assert result["map"] == expected
        # The limbs point where SMPL's do; the torso keeps the skeleton's own carriage (its
        # angles are where the two skeletons put their spine and neck joints).
        m = _module(addon, "retarget").measure(bpy.context, source, target, result, range(1, 120, 13))
        assert m["limb_angles_deg"].mean() < 3.0, (expected, m["limb_angles_deg"].mean())
        assert m["angles_deg"].mean() < 8.0, (expected, m["angles_deg"].mean())


def test_unknown_rig_names_its_gaps_and_takes_picked_bones(addon, bandai_bvh):
    source = _source(addon, bandai_bvh)
    names = list(MIXAMO)
    names[18] = "Elbow_L_custom"
    target = _build_rig(names, prefix="mixamorig:")
    s = bpy.context.scene.sinc
    s.retarget_target = target
    bpy.context.view_layer.objects.active = source
    before = scene_snapshot()
    with pytest.raises(RuntimeError, match="left_elbow"):  # the operator's ERROR report
        bpy.ops.sinc.retarget()
    assert scene_snapshot() == before, "a failed retarget leaves the scene as it was"
    assert [p.joint for p in s.retarget_picks] == ["left_elbow"]
    s.retarget_picks[0].bone = "mixamorig:Elbow_L_custom"
    assert bpy.ops.sinc.retarget() == {'FINISHED'}
    assert target.animation_data.action is not None
    assert target.get("sinc_retarget_map") == "mixamo"
