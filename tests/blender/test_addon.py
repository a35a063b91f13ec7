"""The add-on inside Blender: registration, armature, keyframes, FK agreement, undo, errors,
composition and export. Real motions come from the Bandai-Namco archive (skipped if absent)."""
import os

import numpy as np
import pytest
from conftest import bpy, scene_snapshot

import sinc


def _armatures():
    return [o for o in bpy.data.objects if o.type == 'ARMATURE' and o.get("sinc_smpl")]


def _ops(addon):
    import importlib
    return importlib.import_module(addon.__name__ + ".operators")


def _bone_heads(obj):
    depsgraph = bpy.context.evaluated_depsgraph_get()
    evaluated = obj.evaluated_get(depsgraph)
    return np.array([evaluated.pose.bones[name].head for name in sinc.JOINT_NAMES])


def test_addon_registers_operators_panels_and_properties(addon):
    for op in ("generate", "import_motion", "compose", "export", "action_add", "action_remove", "action_relabel"):
        assert hasattr(bpy.ops.sinc, op), op
    for panel in ("SINC_PT_generate", "SINC_PT_compose", "SINC_PT_export"):
        assert hasattr(bpy.types, panel), panel
    assert hasattr(bpy.types, "SINC_UL_actions")
    assert bpy.context.scene.sinc.seconds == pytest.approx(5.0)


def test_registering_twice_is_harmless(addon):
    addon.register()
    addon.unregister()
    addon.register()
    assert hasattr(bpy.types.Scene, "sinc")


def test_armature_has_smpl_bones_along_z_with_rest_heads(addon, bandai_bvh):
    obj = _ops(addon).import_to_scene(bpy.context, bandai_bvh, fps=20)
    assert sorted(b.name for b in obj.data.bones) == sorted(sinc.JOINT_NAMES)
    bones = [obj.data.bones[name] for name in sinc.JOINT_NAMES]
    heads = sinc.armature_rest_heads()
    parents = sinc.joint_parents()
    for j, bone in enumerate(bones):
        np.testing.assert_allclose(bone.head_local, heads[j], atol=1e-6)
        direction = (np.array(bone.tail_local) - np.array(bone.head_local)) / bone.length
        np.testing.assert_allclose(direction, (0, 0, 1), atol=1e-6)
        # roll 0 along +Z: the bone frame is exactly SMPL's Y-up frame turned Z up
        np.testing.assert_allclose(np.array(bone.matrix_local.to_3x3()), [[1, 0, 0], [0, 0, -1], [0, 1, 0]], atol=1e-6)
        assert (bone.parent.name if bone.parent else None) == (sinc.JOINT_NAMES[parents[j]] if parents[j] >= 0 else None)
    mannequin = [c for c in obj.children if c.type == 'MESH']
    assert len(mannequin) == 1
    mesh = mannequin[0]
    assert mesh.modifiers[0].type == 'ARMATURE' and mesh.modifiers[0].object == obj
    assert {g.name for g in mesh.vertex_groups} <= set(sinc.JOINT_NAMES)
    assert len(mesh.data.materials) == 6


def test_fcurves_hold_the_native_channels(addon, bandai_bvh):
    obj = _ops(addon).import_to_scene(bpy.context, bandai_bvh, fps=20)
    motion = sinc.load_bvh(bandai_bvh, fps=20)
    quats, loc = sinc.armature_channels(motion)
    import importlib
    fcurves = importlib.import_module(addon.__name__ + ".keyframes").fcurves_of(obj)  # no action.fcurves in 5.0
    assert len(fcurves) == 24 * 4 + 3
    groups = {fc.group.name for fc in fcurves if fc.group is not None}
    assert groups == set(sinc.JOINT_NAMES), "one group per bone, named after it"
    by_key = {(fc.data_path, fc.array_index): fc for fc in fcurves}
    for b in (0, 3, 16, 21, 23):
        for i in range(4):
            fc = by_key[(f'pose.bones["{sinc.JOINT_NAMES[b]}"].rotation_quaternion', i)]
            co = np.empty(2 * len(fc.keyframe_points), dtype=np.float32)
            fc.keyframe_points.foreach_get("co", co)
            np.testing.assert_array_equal(co[0::2], np.arange(1, motion.frames + 1))
            np.testing.assert_allclose(co[1::2], quats[:, b, i], atol=1e-7)
    fc = by_key[('pose.bones["pelvis"].location', 2)]
    assert fc.evaluate(10) == pytest.approx(loc[9, 2], abs=1e-6)
    # quaternions are sign-continuous: no frame-to-frame flip through the long way round
    q = quats.astype(np.float64)
    assert (np.einsum("tbi,tbi->tb", q[1:], q[:-1]) >= 0).all()
    scene = bpy.context.scene  # a 20 fps scene keeps its rate and its own range (1-250)
    assert scene.render.fps / scene.render.fps_base == pytest.approx(20.0)
    assert (scene.frame_start, scene.frame_end) == (1, 250)


def test_native_forward_kinematics_equals_blender_bone_heads(addon, bandai_bvh):
    motion = sinc.load_bvh(bandai_bvh, fps=20)
    obj = _ops(addon).import_to_scene(bpy.context, bandai_bvh, fps=20)
    joints = motion.joints(24)
    worst = 0.0
    for t in list(range(0, motion.frames, 7)) + [motion.frames - 1]:
        bpy.context.scene.frame_set(t + 1)
        worst = max(worst, float(np.abs(_bone_heads(obj) - joints[t]).max()))
    assert worst < 1e-4, f"largest joint difference {worst} m"


def test_keyframes_read_back_to_the_same_motion(addon, bandai_bvh):
    import importlib
    keyframes = importlib.import_module(addon.__name__ + ".keyframes")
    obj = _ops(addon).import_to_scene(bpy.context, bandai_bvh, fps=20)
    back = keyframes.read_motion(obj, 20.0)
    motion = sinc.load_bvh(bandai_bvh, fps=20)
    np.testing.assert_allclose(back.joints(22), motion.joints(22), atol=1e-5)


def test_undo_removes_the_imported_armature(addon, bandai_bvh):
    bpy.ops.ed.undo_push(message="before import")
    before = scene_snapshot()
    # ('EXEC_DEFAULT', True): push an undo step as the UI does (scripted calls do not by default)
    assert bpy.ops.sinc.import_motion('EXEC_DEFAULT', True, filepath=bandai_bvh, fps=20) == {'FINISHED'}
    assert len(_armatures()) == 1
    bpy.ops.ed.undo()
    assert _armatures() == []
    assert scene_snapshot() == before
    assert scene_snapshot() == before  # objects, actions, meshes, armatures and collections


def test_missing_file_reports_an_error_and_leaves_the_scene(addon):
    before = scene_snapshot()
    with pytest.raises(RuntimeError, match="no-such-take.bvh"):
        bpy.ops.sinc.import_motion(filepath="/nonexistent/no-such-take.bvh")
    assert scene_snapshot() == before


def test_corrupt_bvh_reports_file_and_line_and_leaves_the_scene(addon, tmp_path):
    bad = tmp_path / "broken.bvh"
    bad.write_text("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n")
    before = scene_snapshot()
    with pytest.raises(RuntimeError, match="broken.bvh"):
        bpy.ops.sinc.import_motion(filepath=str(bad))
    assert scene_snapshot() == before


def test_generate_without_actions_reports_an_error_and_leaves_the_scene(addon):
    before = scene_snapshot()
    with pytest.raises(RuntimeError, match="action"):
        bpy.ops.sinc.generate()
    assert scene_snapshot() == before


def test_failure_while_building_removes_everything_half_made(addon, bandai_bvh, monkeypatch):
    import importlib
    keyframes = importlib.import_module(addon.__name__ + ".keyframes")
    before = scene_snapshot()

    def broken(*args, **kwargs):
        raise RuntimeError("simulated failure while keying")
    monkeypatch.setattr(keyframes, "write_motion", broken)
    with pytest.raises(RuntimeError, match="simulated"):
        bpy.ops.sinc.import_motion(filepath=bandai_bvh)
    assert scene_snapshot() == before


def test_action_rows_are_labelled_and_can_be_overridden(addon):
    bpy.ops.sinc.action_add(text="wave with the right hand")
    item = bpy.context.scene.sinc.actions[0]
    assert list(item.parts) == [n in sinc.involved_parts("wave with the right hand") for n in sinc.PART_NAMES]
    item.use_auto_parts = False
    item.parts = (True,) * 6
    item.text = "kick with the left leg"  # manual parts stay
    assert list(item.parts) == [True] * 6
    bpy.ops.sinc.action_relabel()
    assert item.use_auto_parts and list(item.parts) == [n in sinc.involved_parts("kick with the left leg") for n in sinc.PART_NAMES]
    bpy.ops.sinc.action_remove()
    assert len(bpy.context.scene.sinc.actions) == 0


def test_compose_operator_gives_the_api_result(addon, bandai_bvh, bandai_wave_bvh):
    ops = _ops(addon)
    walk = ops.import_to_scene(bpy.context, bandai_bvh, fps=20)
    wave = ops.import_to_scene(bpy.context, bandai_wave_bvh, fps=20)
    s = bpy.context.scene.sinc
    s.armature_a, s.armature_b = walk, wave
    s.parts_a = (True, True, False, False, True, True)
    s.parts_b = (False, False, False, True, False, False)
    assert bpy.ops.sinc.compose() == {'FINISHED'}
    result = [o for o in _armatures() if o not in (walk, wave)]
    assert len(result) == 1
    expected = sinc.compose(sinc.load_bvh(bandai_bvh, fps=20), sinc.load_bvh(bandai_wave_bvh, fps=20),
                            ["global", "torso", "left_leg", "right_leg"], ["right_arm"])
    bpy.context.scene.frame_set(11)
    np.testing.assert_allclose(_bone_heads(result[0])[:22], expected.joints(22)[10], atol=1e-4)


def test_export_writes_npz_bvh_fbx_and_gltf(addon, bandai_bvh, tmp_path):
    ops = _ops(addon)
    obj = ops.import_to_scene(bpy.context, bandai_bvh, fps=20)
    motion = sinc.load_bvh(bandai_bvh, fps=20)
    for fmt in ("NPZ", "BVH", "FBX", "GLTF"):
        path = ops.export_armature(bpy.context, obj, str(tmp_path / f"out_{fmt}"), fmt)
        assert os.path.getsize(path) > 1000, fmt
    for ext in ("npz", "bvh"):
        back = sinc.load(str(tmp_path / f"out_{ext.upper()}.{ext}"))
        np.testing.assert_allclose(back.joints(22), motion.joints(22), atol=1e-4)


def test_generate_operator_builds_samples(addon, model_path):
    s = bpy.context.scene.sinc
    for text in ("walk in a circle", "wave with the right hand"):
        bpy.ops.sinc.action_add(text=text)
    s.seconds, s.samples = 2.0, 2
    bpy.ops.ed.undo_push(message="before generate")
    before = scene_snapshot()
    assert bpy.ops.sinc.generate('EXEC_DEFAULT', True) == {'FINISHED'}
    arms = _armatures()
    assert len(arms) == 2
    assert arms[0].name.startswith("walk in a circle")
    motions = sinc.generate(["walk in a circle", "wave with the right hand"], seconds=2.0, samples=2)
    bpy.context.scene.frame_set(5)
    by_name = sorted(arms, key=lambda o: o.name)
    np.testing.assert_allclose(_bone_heads(by_name[0])[:22], motions[0].joints(22)[4], atol=1e-4)
    bpy.ops.ed.undo()
    assert _armatures() == []
    assert scene_snapshot() == before


def test_compose_method_uses_the_rows_body_parts(addon, model_path):
    s = bpy.context.scene.sinc
    bpy.ops.sinc.action_add(text="walk forwards")
    bpy.ops.sinc.action_add(text="wave with the right hand")
    walk, wave = s.actions[0], s.actions[1]
    walk.use_auto_parts = wave.use_auto_parts = False
    walk.parts = (True, True, False, False, True, True)
    wave.parts = (False, False, False, True, False, False)
    s.method, s.seconds, s.samples, s.seed = 'COMPOSE', 2.0, 1, 3
    assert bpy.ops.sinc.generate() == {'FINISHED'}
    (obj,) = _armatures()
    import importlib
    keyframes = importlib.import_module(addon.__name__ + ".keyframes")
    composite = keyframes.read_motion(obj, obj["sinc_fps"])
    # the core's compose (the add-on hands it the rows' parts) generates each action alone, action
    # i from seed + 1000003 * i, and lays the wave's right arm over the walk; the same seed and parts
    # through sinc.generate give the same motion
    wave_alone = sinc.generate(["wave with the right hand"], seconds=2.0, seed=3 + 1000003)[0]
    api = sinc.generate(["walk forwards", "wave with the right hand"], seconds=2.0, seed=3, method="compose",
                        parts=[["global", "torso", "left_leg", "right_leg"], ["right_arm"]])[0]
    np.testing.assert_allclose(sinc.axis_angle_to_matrix(composite.poses[:, :22]),
                               sinc.axis_angle_to_matrix(api.poses), atol=1e-5)
    frames = composite.frames
    for j in sinc.part_joints("right_arm"):
        np.testing.assert_allclose(sinc.axis_angle_to_matrix(composite.poses[:, j]),
                                   sinc.axis_angle_to_matrix(wave_alone.poses[:frames, j]), atol=1e-5)


def test_compose_panel_takes_parts_from_the_armature_text(addon, bandai_wave_bvh):
    obj = _ops(addon).import_to_scene(bpy.context, bandai_wave_bvh, fps=20)
    obj["sinc_text"] = "wave with the right hand"
    s = bpy.context.scene.sinc
    s.armature_b = obj
    assert list(s.parts_b) == [False, False, False, True, False, False]


def test_timeline_generates_one_armature_spanning_the_tracks(addon, model_path):
    s = bpy.context.scene.sinc
    bpy.ops.sinc.action_add(text="walk forward")
    bpy.ops.sinc.action_add(text="wave with the right hand")
    walk, wave = s.actions[0], s.actions[1]
    walk.start, walk.end, walk.track = 0.0, 4.0, 0
    wave.start, wave.end, wave.track = 1.0, 3.0, 1
    s.use_timeline, s.samples, s.seed = True, 1, 2
    bpy.ops.ed.undo_push(message="before timeline")
    before = scene_snapshot()
    assert bpy.ops.sinc.generate('EXEC_DEFAULT', True) == {'FINISHED'}
    (obj,) = _armatures()
    scene = bpy.context.scene
    import importlib
    pelvis = importlib.import_module(addon.__name__ + ".keyframes").fcurves_of(obj)[0]
    assert len(pelvis.keyframe_points) == 80  # 4 s at the scene's (the model's) 20 fps
    expected = sinc.generate_timeline([{"text": "walk forward", "start": 0, "end": 4, "track": 0},
                                       {"text": "wave with the right hand", "start": 1, "end": 3, "track": 1}],
                                      seed=2)[0]
    scene.frame_set(scene.frame_start + 40)
    np.testing.assert_allclose(_bone_heads(obj)[:22], expected.joints(22)[40], atol=1e-4)
    # overlapping rows on one track are refused with the entries named, the scene untouched
    wave.track = 0
    with pytest.raises(RuntimeError, match="overlaps"):
        bpy.ops.sinc.generate()
    bpy.ops.ed.undo()
    assert _armatures() == []
    assert scene_snapshot() == before


def test_unknown_words_are_a_warning_and_no_known_word_an_error(addon, model_path):
    import importlib
    operators = importlib.import_module(addon.__name__ + ".operators")
    reports = []
    operators.generate_to_scene(bpy.context, report=lambda level, msg: reports.append((level, msg)),
                                actions=["walk blorfly"], seconds=1.0, samples=1)
    assert reports == [({'WARNING'}, "SINC: unknown words skipped: blorfly")]
    bpy.context.scene.sinc.actions.clear()
    bpy.ops.sinc.action_add(text="xqzv blorf")
    before = scene_snapshot()
    with pytest.raises(RuntimeError, match="no word is known"):
        bpy.ops.sinc.generate()
    assert scene_snapshot() == before


def test_generate_fits_the_animators_scene_and_leaves_its_timing(addon, model_path):
    """A 24 fps scene (frames 1001-1240, playhead 1010) with another animated object: Generate
    for 5 s keys the motion from the playhead at the scene's rate (120 frames) and changes
    neither the scene's rate and range nor the other object's keys."""
    import importlib
    keyframes = importlib.import_module(addon.__name__ + ".keyframes")
    scene = bpy.context.scene
    scene.render.fps, scene.render.fps_base = 24, 1.0
    scene.frame_start, scene.frame_end = 1001, 1240
    scene.frame_set(1010)
    cube = bpy.data.objects["Cube"]
    for frame, x in ((1001, 0.0), (1100, 2.0), (1240, -1.0)):
        cube.location.x = x
        cube.keyframe_insert("location", index=0, frame=frame)
    cube_keys = [tuple(k.co) for k in cube.animation_data.action.fcurves[0].keyframe_points]
    bpy.ops.sinc.action_add(text="walk forward")
    s = scene.sinc
    s.seconds, s.samples = 5.0, 1
    assert bpy.ops.sinc.generate('EXEC_DEFAULT', True) == {'FINISHED'}
    assert (scene.render.fps, scene.render.fps_base, scene.frame_start, scene.frame_end) == (24, 1.0, 1001, 1240)
    assert scene.frame_current == 1010
    assert [tuple(k.co) for k in cube.animation_data.action.fcurves[0].keyframe_points] == cube_keys
    arm = _armatures()[0]
    pelvis = next(fc for fc in keyframes.fcurves_of(arm) if fc.data_path == keyframes.quat_path(sinc.JOINT_NAMES[0]))
    frames = [k.co[0] for k in pelvis.keyframe_points]
    assert frames[0] == 1010 and len(frames) == 120 and frames[-1] == 1129
    assert arm["sinc_fps"] == 24.0
    # Its joints are the model's 20 fps motion at 24 fps (frame k at k / 24 s).
    motion = sinc.generate(["walk forward"], seconds=5.0)[0]
    expected = keyframes.at_rate(motion, 24.0)
    assert expected.frames == 120
    for k in (0, 37, 119):
        scene.frame_set(1010 + k)
        np.testing.assert_allclose(_bone_heads(arm)[:22], expected.joints(22)[k], atol=1e-3)
    # The same sample read at 20 fps differs: the resampling is real (a frame at 1/24 s steps).
    assert np.abs(expected.joints(22)[37] - motion.joints(22)[37]).max() > 1e-3
    # Asked for, the scene takes the motion's own rate and range, from a chosen start frame.
    s.use_scene_timing, s.use_playhead, s.start_frame = True, False, 5
    assert bpy.ops.sinc.generate('EXEC_DEFAULT', True) == {'FINISHED'}
    assert (scene.render.fps, scene.frame_start, scene.frame_end) == (20, 5, 104)


@pytest.mark.parametrize("rate", [25.0, 30000 / 1001, 60.0])
def test_motions_land_at_any_scene_rate(addon, bandai_bvh, rate):
    import importlib
    keyframes = importlib.import_module(addon.__name__ + ".keyframes")
    scene = bpy.context.scene
    scene.render.fps = round(rate)
    scene.render.fps_base = round(rate) / rate
    obj = _ops(addon).import_to_scene(bpy.context, bandai_bvh, fps=20)
    source = sinc.load_bvh(bandai_bvh, fps=20)
    back = keyframes.read_motion(obj, keyframes.scene_rate(scene))
    assert back.frames == round(source.frames * rate / 20)
    np.testing.assert_allclose(back.joints(22), keyframes.at_rate(source, rate).joints(22), atol=1e-5)
    assert abs(keyframes.scene_rate(scene) - rate) < 1e-5  # the scene kept its rate (fps_base is a float32)
