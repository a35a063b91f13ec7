"""Blender-side speed, in one run (numbers go to docs/ADDON.md):

    blender -b --factory-startup --python scripts/bench-blender.py [-- --frames 300 --repeat 3]

1. Keyframe writing for 24 bones x N frames (+ pelvis location): the add-on's bulk writer
   (fcurves.new + keyframe_points.add + foreach_set) against keyframe_insert per bone and frame.
2. End-to-end Generate operator for one 5 s sample with the default model (when it exists):
   text -> model -> armature + mannequin + keyframes, as the panel's button runs it.
"""
import argparse
import glob
import os
import sys
import time

import bpy

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if glob.glob(os.path.join(ROOT, "python", "sinc", "_native*.so")):  # the in-tree build, else PYTHONPATH
    sys.path.insert(0, os.path.join(ROOT, "python"))


def args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser()
    p.add_argument("--frames", type=int, default=300)
    p.add_argument("--repeat", type=int, default=3)
    return p.parse_args(argv)


def test_motion(frames):
    import sinc
    cache = os.environ.get("SINC_DATA_CACHE") or os.path.join(ROOT, "build", "data-cache")
    files = sorted(glob.glob(os.path.join(cache, "bandai-namco-2/*/data/*_walk_normal_00*.bvh")))
    if files:
        m = sinc.load_bvh(files[0], fps=30)
        while m.frames < frames:  # long enough: repeat the take
            m = sinc.Motion(__import__("numpy").concatenate([m.poses, m.poses]),
                            __import__("numpy").concatenate([m.trans, m.trans]), m.fps)
        return m.slice(0, frames), os.path.basename(files[0])
    import numpy as np
    rng = np.random.default_rng(0)
    return sinc.Motion(np.cumsum(rng.normal(scale=0.02, size=(frames, 22, 3)), axis=0),
                       np.zeros((frames, 3)), 30), "random walk"


def main():
    a = args()
    import addon_utils
    import importlib
    sys.path.insert(0, os.path.join(ROOT, "build-bench-addons"))
    os.makedirs(os.path.join(ROOT, "build-bench-addons"), exist_ok=True)
    link = os.path.join(ROOT, "build-bench-addons", "sinc_blender")
    if not os.path.exists(link):
        os.symlink(os.path.join(ROOT, "addon"), link)
    addon_utils.enable("sinc_blender", default_set=True)
    import sinc
    armature = importlib.import_module("sinc_blender.armature")
    keyframes = importlib.import_module("sinc_blender.keyframes")
    motion, source = test_motion(a.frames)
    quats, loc = sinc.armature_channels(motion)
    ctx = bpy.context
    bulk, insert = [], []
    for _ in range(a.repeat):
        obj, created = armature.create_smpl_armature(ctx, "bench_bulk", with_mesh=False)
        t = time.perf_counter()
        keyframes.write_channels(obj, quats, loc, sinc.JOINT_NAMES)
        bulk.append(time.perf_counter() - t)
        armature.remove_objects(created)

        obj, created = armature.create_smpl_armature(ctx, "bench_insert", with_mesh=False)
        bones = [obj.pose.bones[n] for n in sinc.JOINT_NAMES]
        t = time.perf_counter()
        for f in range(motion.frames):
            for b, pb in enumerate(bones):
                pb.rotation_quaternion = quats[f, b].tolist()
                pb.keyframe_insert("rotation_quaternion", frame=f + 1, group=pb.name)
            bones[0].location = loc[f].tolist()
            bones[0].keyframe_insert("location", frame=f + 1, group=bones[0].name)
        insert.append(time.perf_counter() - t)
        armature.remove_objects(created)
    print(f"BENCH keyframes: {len(sinc.JOINT_NAMES)} bones x {motion.frames} frames ({source}), best of {a.repeat}: "
          f"bulk writer {min(bulk) * 1000:.1f} ms, keyframe_insert {min(insert) * 1000:.1f} ms "
          f"({min(insert) / min(bulk):.0f}x)")

    model = sinc.default_model_path()
    if "model" not in sinc._native.AVAILABLE or model is None or not model.is_file():
        print("BENCH generate: skipped (no default model yet)")
        return
    t = time.perf_counter()
    sinc.load_model()
    load_s = time.perf_counter() - t
    s = ctx.scene.sinc
    s.actions.clear()
    for text in ("walk in a circle", "wave with the right hand"):
        s.actions.add().text = text
    s.seconds, s.samples = 5.0, 1
    times = []
    for _ in range(a.repeat):
        t = time.perf_counter()
        assert bpy.ops.sinc.generate() == {'FINISHED'}
        times.append(time.perf_counter() - t)
    from sinc_blender import generation
    t = time.perf_counter()
    generation.generate_motions(["walk in a circle", "wave with the right hand"], seconds=5.0)
    model_only = time.perf_counter() - t
    print(f"BENCH generate: Generate operator, 1 sample x 5 s, 2 actions, best of {a.repeat}: "
          f"{min(times) * 1000:.0f} ms end to end (model alone {model_only * 1000:.0f} ms; "
          f"first model load {load_s * 1000:.0f} ms, not included)")


main()
