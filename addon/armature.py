"""The SMPL armature and its mannequin mesh (DESIGN §6).

24 bones with SMPL names; every bone points along +Z with roll 0 and its head at the SMPL
rest joint turned Z up, so SMPL local rotations apply directly as rotation_quaternion
(the native ``sinc.armature_channels`` does the root correction). All geometry comes from
the native side (``sinc.armature_rest_heads``, ``sinc.mannequin_mesh``).
"""
from __future__ import annotations

import contextlib

import bpy

# Mannequin colours per body part, in sinc.PART_NAMES order (global, torso, arms, legs).
PART_COLOURS = (
    (0.45, 0.45, 0.50, 1.0),  # global (pelvis)
    (0.90, 0.75, 0.35, 1.0),  # torso (spine, neck, head)
    (0.20, 0.45, 0.90, 1.0),  # left arm
    (0.90, 0.25, 0.20, 1.0),  # right arm
    (0.20, 0.70, 0.35, 1.0),  # left leg
    (0.95, 0.55, 0.15, 1.0),  # right leg
)
SMPL_ARMATURE_TAG = "sinc_smpl"  # custom property marking our armatures


def is_smpl_armature(obj) -> bool:
    return obj is not None and obj.type == 'ARMATURE' and bool(obj.get(SMPL_ARMATURE_TAG))


def material(name: str, colour, roughness: float = 0.6):
    """The named material, made once with this base colour (viewport and Principled BSDF)."""
    mat = bpy.data.materials.get(name)
    if mat is None:
        mat = bpy.data.materials.new(name)
        mat.diffuse_color = colour
        mat.use_nodes = True
        bsdf = mat.node_tree.nodes.get("Principled BSDF")
        if bsdf is not None:
            bsdf.inputs["Base Color"].default_value = colour
            bsdf.inputs["Roughness"].default_value = roughness
    return mat


@contextlib.contextmanager
def edit_mode(context, obj):
    """obj's edit mode (its edit bones), back to object mode and the previous active object after."""
    view_layer = context.view_layer
    previous = view_layer.objects.active
    view_layer.objects.active = obj
    bpy.ops.object.mode_set(mode='EDIT')
    try:
        yield obj.data
    finally:
        bpy.ops.object.mode_set(mode='OBJECT')
        view_layer.objects.active = previous


def _part_materials():
    import sinc
    return [material(f"SINC_{name}", colour) for name, colour in zip(sinc.PART_NAMES, PART_COLOURS)]


def _build_bones(context, obj) -> None:
    import sinc
    heads = sinc.armature_rest_heads()
    lengths = sinc.armature_bone_lengths()
    parents = sinc.joint_parents()
    with edit_mode(context, obj) as data:
        edit_bones = data.edit_bones
        bones = []
        for j, name in enumerate(sinc.JOINT_NAMES):
            bone = edit_bones.new(name)
            x, y, z = (float(v) for v in heads[j])
            bone.head = (x, y, z)
            bone.tail = (x, y, z + float(lengths[j]))
            bone.roll = 0.0
            bones.append(bone)
        for j, p in enumerate(parents):
            if p >= 0:
                bones[j].parent = bones[p]
                bones[j].use_connect = False


def _build_mannequin(obj, name: str, collection):
    import sinc
    data = sinc.mannequin_mesh()
    mesh = bpy.data.meshes.new(f"{name}_mesh")
    mesh.from_pydata(data["vertices"].tolist(), [], data["faces"].tolist())
    for mat in _part_materials():
        mesh.materials.append(mat)
    mesh.polygons.foreach_set("material_index", data["face_part"].astype("int32"))
    mesh.update()
    mannequin = bpy.data.objects.new(f"{name}_mannequin", mesh)
    collection.objects.link(mannequin)
    bones = data["vertex_bone"]
    for j, bone in enumerate(sinc.JOINT_NAMES):
        indices = [int(i) for i in (bones == j).nonzero()[0]]
        if indices:
            mannequin.vertex_groups.new(name=bone).add(indices, 1.0, 'REPLACE')
    mannequin.parent = obj
    modifier = mannequin.modifiers.new("Armature", 'ARMATURE')
    modifier.object = obj
    return mannequin


def create_smpl_armature(context, name: str, *, collection=None, with_mesh: bool = True,
                         location=(0.0, 0.0, 0.0)):
    """A new SMPL armature object (plus its mannequin) in collection (default: the scene's).

    Returns (armature_object, [all created objects])."""
    collection = collection or context.scene.collection
    arm = bpy.data.armatures.new(f"{name}_armature")
    arm.display_type = 'WIRE'  # thin: the mannequin is what people look at
    obj = bpy.data.objects.new(name, arm)
    obj[SMPL_ARMATURE_TAG] = True
    obj.location = location
    collection.objects.link(obj)
    created = [obj]
    _build_bones(context, obj)
    for pose_bone in obj.pose.bones:
        pose_bone.rotation_mode = 'QUATERNION'
    if with_mesh:
        created.append(_build_mannequin(obj, name, collection))
    return obj, created


def remove_objects(objects) -> None:
    """Removes objects and the data they alone used (armatures, meshes, actions)."""
    for obj in objects:
        data = obj.data
        action = obj.animation_data.action if obj.animation_data else None
        bpy.data.objects.remove(obj, do_unlink=True)
        if data is not None and data.users == 0:
            if isinstance(data, bpy.types.Armature):
                bpy.data.armatures.remove(data)
            elif isinstance(data, bpy.types.Mesh):
                bpy.data.meshes.remove(data)
        if action is not None and action.users == 0:
            bpy.data.actions.remove(action)


def object_name(text: str, index: int, count: int) -> str:
    """Objects are named after the text; samples get a suffix."""
    base = " ".join(text.split())[:48] or "motion"
    return base if count == 1 else f"{base} #{index + 1}"


CHARACTERS = ("mannequin", "boxes", "none")  # what stands on each motion


def add_motions(context, motions, text: str, *, spacing: float = 1.5, with_mesh: bool = True,
                frame_start: int | None = None, set_scene_timing: bool = False, character: str = "boxes"):
    """Creates one keyed armature per motion, side by side along X, in a new collection named
    after the text, keyed from frame_start (None: the playhead). The scene's frame rate and range
    stay as they are: the motions are resampled to the scene's rate (changing a scene's rate would
    retime all its other animation); with set_scene_timing the motions keep their own rate and the
    scene takes it and their range. character: "mannequin" adds the skinned CC0 mannequin keyed
    through the rig retargeting (the SMPL armature, hidden, keeps the motion), "boxes" the SMPL
    armature's box mesh (when with_mesh), "none" the bare armature. On any error nothing stays
    behind.

    Returns the SMPL armature objects."""
    from . import keyframes
    if character not in CHARACTERS:
        raise ValueError(f"character must be one of {', '.join(CHARACTERS)}, got '{character}'")
    scene = context.scene
    start = scene.frame_current if frame_start is None else int(frame_start)
    if not set_scene_timing:
        motions = [keyframes.at_rate(m, keyframes.scene_rate(scene)) for m in motions]
    collection = bpy.data.collections.new(object_name(text, 0, 1))
    scene.collection.children.link(collection)
    created, armatures = [], []
    try:
        for i, motion in enumerate(motions):
            name = object_name(text, i, len(motions))
            boxes = with_mesh and character == "boxes"
            obj, objs = create_smpl_armature(context, name, collection=collection, with_mesh=boxes,
                                             location=(i * spacing, 0.0, 0.0))
            created.extend(objs)
            obj["sinc_text"] = text
            obj["sinc_fps"] = float(motion.fps)
            keyframes.write_motion(obj, motion, action_name=f"{name}_action", frame_start=start)
            armatures.append(obj)
            if character == "mannequin":
                from . import character as characters
                created.extend(characters.add_driven_character(context, obj, collection))
        if motions and set_scene_timing:
            keyframes.set_scene_timing(scene, motions[0].fps, max(m.frames for m in motions), start)
    except Exception:
        remove_objects(created)
        bpy.data.collections.remove(collection)
        raise
    return armatures
