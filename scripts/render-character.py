"""Renders of the skinned mannequin doing a generated motion (README, docs): a strip of frames
seen from the side, the body followed by the camera, Blender's Workbench (materials, studio
light) or Cycles.

    blender -b --factory-startup --python scripts/render-character.py -- \
        --action "walk forward" --action "wave with the right hand" --frames 10,25,40,55,70,85 \
        --out docs/images/mannequin-walk-wave.png [--model M.sinc] [--seed 0] [--cell 360 480]
"""
import argparse
import os
import sys

import bpy
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "addon"))
import batch  # noqa: E402 - the add-on's own batch helpers (add-on import, floor, light)


def main() -> int:
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--action", action="append", required=True)
    ap.add_argument("--seconds", type=float, default=5.0)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--model", default=None)
    ap.add_argument("--frames", default="10,25,40,55,70,85", help="frames of the 20 fps motion, from 0")
    ap.add_argument("--cell", type=int, nargs=2, default=(360, 480), metavar=("W", "H"))
    ap.add_argument("--view", default="side", choices=("side", "front"))
    ap.add_argument("--engine", default="workbench", choices=("workbench", "cycles"))
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    addon = batch._ensure_addon()
    from importlib import import_module
    armature = import_module(addon.__name__ + ".armature")
    generation = import_module(addon.__name__ + ".generation")
    scene = bpy.context.scene
    for obj in list(scene.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    text, motions = generation.generate_motions(args.action, seconds=args.seconds, seed=args.seed,
                                                model_path=args.model)
    smpl = armature.add_motions(bpy.context, motions, text, frame_start=0, set_scene_timing=True,
                                character="mannequin")
    batch._stage(scene, smpl, motions)
    rig = next(o for o in bpy.data.objects if o.get("sinc_character"))
    cam = scene.camera
    for c in list(cam.constraints):
        cam.constraints.remove(c)
    cam.data.lens = 50
    scene.render.resolution_x, scene.render.resolution_y = args.cell
    scene.render.resolution_percentage = 100
    scene.render.engine = "BLENDER_WORKBENCH" if args.engine == "workbench" else "CYCLES"
    scene.display.shading.color_type = 'MATERIAL'
    scene.display.shading.light = 'STUDIO'
    if args.engine == "cycles":
        scene.cycles.device, scene.cycles.samples = 'CPU', 32
    frames = [int(f) for f in args.frames.split(",")]
    cells = []
    tmp = os.path.abspath(args.out) + ".cell.png"
    for f in frames:
        scene.frame_set(f)
        hips = rig.matrix_world @ rig.pose.bones["DEF-hips"].head
        if args.view == "side":
            cam.location, cam.rotation_euler = (hips.x + 0.25, hips.y - 4.2, 1.0), (np.radians(88), 0.0, np.radians(3.4))
        else:
            cam.location, cam.rotation_euler = (hips.x - 4.2, hips.y - 0.2, 1.0), (np.radians(88), 0.0, np.radians(-90))
        scene.render.filepath = tmp
        bpy.ops.render.render(write_still=True)
        image = bpy.data.images.load(tmp)
        pixels = np.array(image.pixels[:], dtype=np.float32).reshape(image.size[1], image.size[0], 4)
        bpy.data.images.remove(image)
        cells.append(pixels)
    os.remove(tmp)
    strip = np.concatenate(cells, axis=1)
    out = bpy.data.images.new("strip", strip.shape[1], strip.shape[0], alpha=True)
    out.pixels[:] = strip.ravel()
    out.filepath_raw = os.path.abspath(args.out)
    out.file_format = 'PNG'
    out.save()
    print(f"render-character: wrote {args.out} ({len(frames)} frames of '{text}')")
    return 0


if __name__ == "__main__":
    sys.exit(main())
