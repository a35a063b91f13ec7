"""Retargeting table and render (docs/RETARGET.md, "Onto user armatures"): a generated motion on
rigs built with Mixamo, Rigify and Unreal names in other rest poses and on the real CMU CC_Base,
HDM05 and Bandai-Namco skeletons, measured with Blender's own pose evaluation.

    blender -b --python scripts/retarget-rigs.py -- [--json out.json] [--render out.png]
"""
import argparse
import json
import os
import sys

import bpy
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests", "blender"))
sys.path.insert(0, os.path.join(ROOT, "python"))
sys.path.insert(0, ROOT)

import sinc  # noqa: E402
from test_retarget import MIXAMO, RIGIFY, _build_rig  # noqa: E402 - the rigs the tests build

UNREAL = ["pelvis", "thigh_l", "thigh_r", "spine_01", "calf_l", "calf_r", "spine_02", "foot_l", "foot_r", "spine_03",
          "ball_l", "ball_r", "neck_01", "clavicle_l", "clavicle_r", "head", "upperarm_l", "upperarm_r",
          "lowerarm_l", "lowerarm_r", "hand_l", "hand_r"]


def _addon():
    import importlib
    sys.path.insert(0, ROOT)
    os.environ.setdefault("SINC_DATA_CACHE", os.path.join(ROOT, "build", "data-cache"))
    return importlib.import_module("addon")


def _sticks(obj, radius=0.025):
    """A box per bone, skinned rigidly, so a render shows the armature."""
    verts, faces, groups = [], [], []
    world = obj.matrix_world
    for b in obj.data.bones:
        h, t = np.array(b.head_local), np.array(b.tail_local)
        axis = t - h
        n = np.linalg.norm(axis)
        if n < 1e-6:
            continue
        u = np.cross(axis, [0, 0, 1] if abs(axis[2]) < 0.9 * n else [1, 0, 0])
        u = u / np.linalg.norm(u) * radius / max(obj.scale[0], 1e-9)
        v = np.cross(axis / n, u)
        base = len(verts)
        for p in (h, t):
            for a, c in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
                verts.append(tuple(p + a * u + c * v))
        faces += [(base + i, base + (i + 1) % 4, base + 4 + (i + 1) % 4, base + 4 + i) for i in range(4)]
        groups.append((b.name, list(range(base, base + 8))))
    mesh = bpy.data.meshes.new(obj.name + "_sticks")
    mesh.from_pydata(verts, [], faces)
    skin = bpy.data.objects.new(obj.name + "_sticks", mesh)
    bpy.context.scene.collection.objects.link(skin)
    skin.parent = obj
    for name, idx in groups:
        skin.vertex_groups.new(name=name).add(idx, 1.0, 'REPLACE')
    skin.modifiers.new("Armature", 'ARMATURE').object = obj
    del world
    return skin


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    ap = argparse.ArgumentParser()
    ap.add_argument("--json")
    ap.add_argument("--render")
    args = ap.parse_args(argv)
    addon = _addon()
    addon.register()
    from addon import armature, character, retarget
    cache = os.environ["SINC_DATA_CACHE"]
    for obj in list(bpy.context.scene.objects):  # no startup cube, camera or light
        bpy.data.objects.remove(obj, do_unlink=True)
    actions = ["walk forward", "wave with the right hand"]
    motion = sinc.generate(actions, seconds=5, seed=0)[0]
    source = armature.add_motions(bpy.context, [motion], " + ".join(actions))[0]
    frames = range(1, motion.frames + 1)
    rigs = [
        ("Mixamo names, A-pose, rolls, Y-up object, cm", lambda: _build_rig(MIXAMO, prefix="mixamorig:")),
        ("Rigify DEF- names, A-pose, rolls, Y-up object, cm", lambda: _build_rig(RIGIFY)),
        ("Unreal names, T-pose, Z-up, m", lambda: _build_rig(UNREAL, a_pose=False, y_up=False, centimetres=False)),
        ("CMU CC_Base (007_03.bvh, T-pose frame)",
         lambda: retarget.add_skeleton_armature(bpy.context, os.path.join(cache, "cmu-subset/cmu/subjects/007/007_03.bvh"))),
        ("HDM05 ASF (HDM_mm.asf rest pose)",
         lambda: retarget.add_skeleton_armature(bpy.context, os.path.join(cache, "hdm05-subset/hdm05/test/3/HDM_mm.asf"))),
        ("Quaternius Mannequin (models/characters, skinned, CC0)",
         lambda: character.create_character(bpy.context, "mannequin")[0]),
        ("Bandai-Namco (walk_normal_001.bvh, frame 0)",
         lambda: retarget.add_skeleton_armature(bpy.context, os.path.join(
             cache, "bandai-namco-2/Bandai-Namco-Research-Motiondataset-2/data/dataset-2_walk_normal_001.bvh"))),
    ]
    rows = []
    cc_base = None
    for i, (label, build) in enumerate(rigs):
        target = build()
        target.location = (1.2 * (i + 1), 0.0, 0.0)
        action, r = retarget.retarget_to_armature(bpy.context, source, target)
        m = retarget.measure(bpy.context, source, target, r, frames)
        low_src, low_dst = m["lowest_feet"].T
        rest_floor = min((target.matrix_world @ target.data.bones[r["bones"][sinc.JOINT_NAMES[j]]].head_local)[2]
                         for j in retarget.FOOT_JOINTS if sinc.JOINT_NAMES[j] in r["bones"])
        row = {"rig": label, "map": r["map"], "bones_mapped": len(r["bones"]), "scale": round(r["scale"], 3),
               "facing_deg": round(r["facing_deg"], 1), "mean_angle_deg": round(float(m["angles_deg"].mean()), 3),
               "max_angle_deg": round(float(m["angles_deg"].max()), 3),
               "limb_mean_angle_deg": round(float(m["limb_angles_deg"].mean()), 3),
               "limb_max_angle_deg": round(float(m["limb_angles_deg"].max()), 3),
               "lowest_foot_m": round(float((low_dst - rest_floor).mean()), 4),
               "smpl_lowest_foot_m_scaled": round(float(r["scale"] * low_src.mean()), 4),
               "min_foot_m": round(float((low_dst - rest_floor).min()), 4)}
        rows.append(row)
        print(json.dumps(row))
        if r["map"] == "cc-base":
            cc_base = target
    if args.json:
        os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
        with open(args.json, "w") as f:
            json.dump({"command": "blender -b --python scripts/retarget-rigs.py -- --json ... --render ...",
                       "motion": " + ".join(actions), "frames": motion.frames, "rigs": rows}, f, indent=1)
    if args.render:
        from addon import batch
        for obj in list(bpy.context.scene.objects):  # keep the SMPL source and the CC_Base rig only
            if obj.type == 'ARMATURE' and obj not in (source, cc_base):
                for child in obj.children:
                    bpy.data.objects.remove(child, do_unlink=True)
                bpy.data.objects.remove(obj, do_unlink=True)
        cc_base.location = (1.0, 0.0, 0.0)
        _sticks(cc_base)
        scene = bpy.context.scene
        batch._stage(scene, [source, cc_base], [motion, motion])
        scene.frame_set(motion.frames // 2)
        batch._render(scene, args.render, "auto", (960, 540))
        print("rendered", args.render)


if __name__ == "__main__":
    main()
