"""The skinned character (the shipped CC0 mannequin, models/characters/): its armature, its mesh
with one vertex group per bone and an Armature modifier, built from ``sinc.load_character``; and
an SMPL armature's motion put on it by the rig retargeting (``retarget.retarget_to_armature``).
"""
from __future__ import annotations

import bpy
import numpy as np

CHARACTER_TAG = "sinc_character"  # custom property: the character file's name on its armature


def _materials(data) -> list:
    from .armature import material
    return [material(f"SINC_{data['name']}_{name}", colour, roughness=0.5) for name, colour in data["materials"]]


def _build_bones(context, obj, data) -> None:
    from mathutils import Matrix
    from .armature import edit_mode
    with edit_mode(context, obj) as armature_data:
        bones = []
        for i, name in enumerate(data["names"]):
            bone = armature_data.edit_bones.new(name)
            bone.head = tuple(float(v) for v in data["heads"][i])
            bone.tail = tuple(float(v) for v in data["tails"][i])
            frame = Matrix([tuple(float(v) for v in row) for row in data["rests"][i]]).to_4x4()
            frame.translation = bone.head
            bone.matrix = frame  # keeps the length: the rest frame's axes give the roll
            bones.append(bone)
        for i, p in enumerate(data["parents"]):
            if p >= 0:
                bones[i].parent = bones[p]
                bones[i].use_connect = False


def _build_mesh(obj, data, name: str, collection):
    mesh = bpy.data.meshes.new(f"{name}_mesh")
    mesh.from_pydata(data["vertices"].tolist(), [], data["triangles"].tolist())
    for mat in _materials(data):
        mesh.materials.append(mat)
    mesh.polygons.foreach_set("material_index", data["triangle_material"].astype(np.int32))
    mesh.polygons.foreach_set("use_smooth", np.ones(len(mesh.polygons), dtype=bool))
    mesh.update()
    body = bpy.data.objects.new(f"{name}_body", mesh)
    collection.objects.link(body)
    bones, weights = data["skin_bones"], data["skin_weights"]
    for b, bone in enumerate(data["names"]):
        vertices, slots = np.nonzero((bones == b) & (weights > 0))
        if len(vertices) == 0:
            continue
        group = body.vertex_groups.new(name=bone)
        for v, w in zip(vertices.tolist(), weights[vertices, slots].tolist()):
            group.add([v], w, 'REPLACE')
    body.parent = obj
    modifier = body.modifiers.new("Armature", 'ARMATURE')
    modifier.object = obj
    return body


def create_character(context, name: str, *, collection=None, location=(0.0, 0.0, 0.0), path: str | None = None):
    """The character's armature and skinned body in collection (default: the scene's).
    Returns (armature object, [created objects])."""
    import os
    import sinc
    data = sinc.load_character(path)
    collection = collection or context.scene.collection
    arm = bpy.data.armatures.new(f"{name}_{data['name']}_armature")
    arm.display_type = 'STICK'
    obj = bpy.data.objects.new(f"{name} ({data['name']})", arm)
    obj[CHARACTER_TAG] = os.path.basename(path or sinc.default_character_path())
    obj.location = location
    obj.show_in_front = False
    collection.objects.link(obj)
    created = [obj]
    _build_bones(context, obj, data)
    created.append(_build_mesh(obj, data, name, collection))
    return obj, created


def is_character(obj) -> bool:
    return obj is not None and obj.type == 'ARMATURE' and bool(obj.get(CHARACTER_TAG))


def add_driven_character(context, source, collection):
    """A character beside nothing else: placed where the SMPL armature `source` is, keyed with
    its motion through the rig retargeting; `source` is hidden (it stays the motion's record for
    Compose, Export and Retarget). Returns [created objects]."""
    from . import retarget
    obj, created = create_character(context, source.name, collection=collection, location=tuple(source.location))
    try:
        retarget.retarget_to_armature(context, source, obj)
        obj["sinc_text"] = source.get("sinc_text", source.name)
        obj["sinc_source"] = source.name
        source.hide_set(True)
        source.hide_render = True
    except Exception:
        from . import armature
        armature.remove_objects(created)
        raise
    return created
