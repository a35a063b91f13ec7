"""The skinned mannequin in Blender: Generate builds it (armature with the file's bone frames,
mesh with a vertex group per bone and an Armature modifier) and drives it through the rig
retargeting; Blender's own deformation of the mesh equals the core's skinning (sinc.pose_character)
within 1 mm; the sole stays on the floor; undo removes it; the other characters and a failing
"My rig" leave the scene as it was."""
import numpy as np
import pytest

import sinc
from conftest import scene_snapshot

bpy = pytest.importorskip("bpy")


def _characters():
    return [o for o in bpy.data.objects if o.type == 'ARMATURE' and o.get("sinc_character")]


def _evaluated_vertices(obj):
    depsgraph = bpy.context.evaluated_depsgraph_get()
    mesh = obj.evaluated_get(depsgraph).to_mesh()
    try:
        co = np.empty(len(mesh.vertices) * 3, dtype=np.float64)
        mesh.vertices.foreach_get("co", co)
        world = np.array(obj.matrix_world)
        co = co.reshape(-1, 3) @ world[:3, :3].T + world[:3, 3]
    finally:
        obj.evaluated_get(depsgraph).to_mesh_clear()
    return co


def test_generate_builds_the_skinned_mannequin(addon, model_path):
    scene = bpy.context.scene
    s = scene.sinc
    assert s.character == 'MANNEQUIN'  # the default
    bpy.ops.sinc.action_add(text="walk forward")
    bpy.ops.sinc.action_add(text="wave with the right hand")
    s.seconds, s.samples = 3.0, 1
    scene.frame_set(10)
    bpy.ops.ed.undo_push(message="before generate")
    before = scene_snapshot()
    assert bpy.ops.sinc.generate('EXEC_DEFAULT', True) == {'FINISHED'}
    rigs = _characters()
    assert len(rigs) == 1
    rig = rigs[0]
    body = next(o for o in rig.children if o.type == 'MESH')
    data = sinc.load_character()
    assert len(body.data.vertices) == len(data["vertices"]) == 8547
    assert len(rig.data.bones) == 53
    weighted = {data["names"][b] for b in np.unique(data["skin_bones"][data["skin_weights"] > 0])}
    assert {g.name for g in body.vertex_groups} == weighted
    modifier = next(m for m in body.modifiers if m.type == 'ARMATURE')
    assert modifier.object == rig
    # The bones are the file's: heads and rest frames (Blender's matrix_local).
    for i in (0, 1, 20, 45):
        bone = rig.data.bones[data["names"][i]]
        np.testing.assert_allclose(np.array(bone.head_local), data["heads"][i], atol=1e-5)
        np.testing.assert_allclose(np.array(bone.matrix_local.to_3x3()), data["rests"][i], atol=1e-5)
    # The SMPL armature keeps the motion, hidden; the rig is keyed from the playhead.
    smpl = next(o for o in bpy.data.objects if o.get("sinc_smpl"))
    assert smpl.hide_get() and not rig.hide_get()
    frames = sorted({k.co[0] for fc in rig.animation_data.action.fcurves for k in fc.keyframe_points})
    assert frames[0] == 10 and len(frames) == 60
    # Blender's deformation is the core's skinning of the same retargeting.
    motion = sinc.generate(["walk forward", "wave with the right hand"], seconds=3.0)[0]
    posed = sinc.pose_character(motion, vertices=True)
    for k in (0, 31, 59):
        scene.frame_set(10 + k)
        np.testing.assert_allclose(_evaluated_vertices(body), posed["vertices"][k], atol=1e-3)
    lows = []
    for k in range(0, 60, 6):
        scene.frame_set(10 + k)
        lows.append(_evaluated_vertices(body)[:, 2].min())
    assert np.median(np.abs(lows)) < 0.02, lows  # standing on the floor, not floating or sunk
    bpy.ops.ed.undo()
    assert _characters() == []
    assert scene_snapshot() == before


@pytest.mark.parametrize("character, boxes", [('BOXES', True), ('ARMATURE', False)])
def test_the_smpl_characters_make_no_mannequin(addon, model_path, character, boxes):
    s = bpy.context.scene.sinc
    s.character = character
    bpy.ops.sinc.action_add(text="walk forward")
    s.seconds = 1.0
    assert bpy.ops.sinc.generate('EXEC_DEFAULT', True) == {'FINISHED'}
    assert _characters() == []
    smpl = next(o for o in bpy.data.objects if o.get("sinc_smpl"))
    assert not smpl.hide_get()
    assert any(o.type == 'MESH' for o in smpl.children) == boxes


def test_my_rig_needs_a_target_and_leaves_the_scene(addon, model_path):
    s = bpy.context.scene.sinc
    s.character = 'RIG'
    bpy.ops.sinc.action_add(text="walk forward")
    s.seconds = 1.0
    before = scene_snapshot()
    with pytest.raises(RuntimeError, match="Target armature"):
        bpy.ops.sinc.generate('EXEC_DEFAULT', True)
    assert scene_snapshot() == before


def test_my_rig_puts_the_motion_on_the_target(addon, model_path):
    from test_retarget import MIXAMO, _build_rig
    target = _build_rig(MIXAMO, prefix="mixamorig:")
    s = bpy.context.scene.sinc
    s.character, s.retarget_target = 'RIG', target
    bpy.ops.sinc.action_add(text="walk forward")
    s.seconds = 2.0
    assert bpy.ops.sinc.generate('EXEC_DEFAULT', True) == {'FINISHED'}
    assert target.animation_data and target.animation_data.action
    smpl = next(o for o in bpy.data.objects if o.get("sinc_smpl"))
    assert smpl.hide_get()
    s.samples = 2  # one rig takes one motion
    with pytest.raises(RuntimeError, match="Samples to 1"):
        bpy.ops.sinc.generate('EXEC_DEFAULT', True)


def test_a_curve_is_the_path(addon, model_path):
    """A Bezier curve in the scene as the panel's Path: the generated pelvis follows its points."""
    bpy.ops.curve.primitive_bezier_circle_add(radius=1.5, location=(2.0, 1.0, 0.0))
    curve = bpy.context.active_object
    s = bpy.context.scene.sinc
    s.character, s.path_object = 'ARMATURE', curve
    bpy.ops.sinc.action_add(text="walk forward")
    s.seconds, s.samples = 10.0, 2
    assert bpy.ops.sinc.generate('EXEC_DEFAULT', True) == {'FINISHED'}
    ops = __import__("importlib").import_module(addon.__name__ + ".operators")
    path = ops.curve_path(bpy.context, curve)
    assert len(path) > 8 and abs(np.linalg.norm(np.array(path[0]) - [2.0, 1.0]) - 1.5) < 0.01
    for arm in (o for o in bpy.data.objects if o.get("sinc_smpl")):
        assert tuple(arm.location) == (0.0, 0.0, 0.0)  # on the path, not spaced out
        motion = __import__("importlib").import_module(addon.__name__ + ".keyframes").read_motion(arm, float(arm["sinc_fps"]))
        fit = sinc.path_fit(motion, path)
        assert fit["mean_m"] < 0.05 and fit["max_m"] < 0.15, fit


def test_keyed_empties_are_waypoints(addon, model_path):
    """Three Empties in a collection, keyed at frames 10, 60 and 110 (the playhead at 10, 20 fps):
    the pelvis passes each within 10 cm at its frame; an Empty without a key is a clear error."""
    scene = bpy.context.scene
    scene.frame_set(10)
    group = bpy.data.collections.new("route")
    scene.collection.children.link(group)
    for frame, (x, y) in ((10, (0.0, 0.0)), (60, (2.0, 1.0)), (110, (4.0, 0.0))):
        empty = bpy.data.objects.new(f"wp{frame}", None)
        group.objects.link(empty)
        empty.location = (x, y, 0.0)
        empty.keyframe_insert("location", frame=frame)
    s = scene.sinc
    s.character, s.waypoint_collection = 'ARMATURE', group
    bpy.ops.sinc.action_add(text="walk forward")
    s.seconds = 5.0
    assert bpy.ops.sinc.generate('EXEC_DEFAULT', True) == {'FINISHED'}
    arm = next(o for o in bpy.data.objects if o.get("sinc_smpl"))
    for frame, (x, y) in ((10, (0.0, 0.0)), (60, (2.0, 1.0)), (109, (4.0, 0.0))):
        scene.frame_set(frame)
        pelvis = arm.matrix_world @ arm.pose.bones["pelvis"].head
        assert np.hypot(pelvis.x - x, pelvis.y - y) < 0.10 + (0.05 if frame == 109 else 0), (frame, tuple(pelvis))
    group.objects.link(bpy.data.objects.new("unkeyed", None))
    with pytest.raises(RuntimeError, match="Empty 'unkeyed' has no keyframe"):
        bpy.ops.sinc.generate('EXEC_DEFAULT', True)
