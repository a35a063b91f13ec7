"""Headless batch generation (render farms, scripts):

    blender -b --python addon/batch.py -- --action "walk in a circle" \
        --action "wave with the right hand" --seconds 5 --samples 3 --out out.blend \
        [--npz out.npz] [--bvh out.bvh] [--render preview.png] [--method sinc] [--seed 0]
    blender -b --python addon/batch.py -- --timeline shot.json --out shot.blend

``--motion FILE`` (repeatable) puts existing .npz/.bvh/.amc motions on armatures instead of
generating. With several samples, --npz/--bvh write one file per sample (name_1.npz, ...).
Exit status: 0 on success, 1 on a usage error or a failure (message on stderr).
"""
from __future__ import annotations

import argparse
import os
import sys
import time


def _argv() -> list[str]:
    return sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []


def parse_args(argv: list[str]) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="blender -b --python addon/batch.py --",
                                description="Generate SINC motions headless and save a .blend.")
    p.add_argument("--action", action="append", default=[], help="an action text (repeat for simultaneous actions)")
    p.add_argument("--motion", action="append", default=[], help="load this motion file instead of generating")
    p.add_argument("--timeline", help="a JSON timeline file (entries with text, start, end, track, parts)")
    p.add_argument("--seconds", type=float, default=5.0)
    p.add_argument("--samples", type=int, default=1)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--method", default="sinc", choices=("sinc", "compose", "single"))
    p.add_argument("--model", default=None, help="model checkpoint (default: the shipped model)")
    p.add_argument("--no-foot-lock", action="store_true", help="the model's raw legs (no foot-contact clean-up)")
    p.add_argument("--spacing", type=float, default=1.5)
    p.add_argument("--character", default="mannequin", choices=("mannequin", "boxes", "none"),
                   help="what performs the motion: the skinned CC0 mannequin (default), the SMPL armature's box "
                        "mesh, or the bare SMPL armature")
    p.add_argument("--keep-scene-timing", action="store_true",
                   help="resample to the scene's frame rate and key from its current frame (default: the new "
                        "scene takes the motion's rate and range)")
    p.add_argument("--out", required=True, help="the .blend to write")
    p.add_argument("--npz", help="also write AMASS .npz")
    p.add_argument("--bvh", help="also write BVH")
    p.add_argument("--render", help="render a preview PNG of the middle frame")
    p.add_argument("--engine", default="auto", choices=("auto", "workbench", "cycles"))
    p.add_argument("--resolution", type=int, nargs=2, default=(960, 540), metavar=("W", "H"))
    args = p.parse_args(argv)
    if sum(bool(x) for x in (args.action, args.motion, args.timeline)) != 1:
        p.error("give --action (repeatable), --motion FILE or --timeline FILE")
    return args


def _source_tree_package(addon_dir: str) -> None:
    """From a source checkout (after `make demo`) the package lives in <repo>/python: make it
    importable when no installed `sinc` is (Blender 4.x ignores PYTHONPATH), so the README's
    batch command works as typed."""
    package_dir = os.path.join(os.path.dirname(os.path.realpath(addon_dir)), "python")
    if not os.path.isfile(os.path.join(package_dir, "sinc", "__init__.py")) or package_dir in sys.path:
        return
    try:
        import sinc  # noqa: F401 - an installed (or bundled) package wins
    except ImportError:
        sys.path.insert(0, package_dir)


def _ensure_addon():
    """Imports the add-on package whether it is installed or run from the source tree."""
    import addon_utils
    # An installed copy, under any repository: "sinc_blender" (legacy add-on, 3.x-4.1) or
    # "bl_ext.<repository>.sinc_blender" (extension, 4.2+). Only names Blender lists are tried
    # (enable() prints failures).
    installed = sorted(m.__name__ for m in addon_utils.modules())
    for name in (n for n in installed if n == "sinc_blender" or n.endswith(".sinc_blender")):
        try:
            addon_utils.enable(name, default_set=False)
            module = sys.modules.get(name)
            if module is not None:
                _source_tree_package(os.path.dirname(module.__file__))  # a link to a checkout
                return module
        except Exception:  # noqa: BLE001 - try the next way
            pass
    here = os.path.dirname(os.path.abspath(__file__))
    parent, name = os.path.split(here)
    if parent not in sys.path:
        sys.path.insert(0, parent)
    _source_tree_package(here)
    import importlib
    module = importlib.import_module(name)
    module.register()
    return module


def _per_sample_paths(path: str, count: int) -> list[str]:
    if count == 1:
        return [path]
    stem, ext = os.path.splitext(path)
    return [f"{stem}_{i + 1}{ext}" for i in range(count)]


def _stage(scene, armatures, motions) -> None:
    """Floor, sun and a camera framing every armature (front view, the bodies face -Y)."""
    import bpy
    import numpy as np
    lows, highs = [], []
    for obj, motion in zip(armatures, motions):
        joints = motion.joints(24) + np.asarray(obj.location)
        lows.append(joints.reshape(-1, 3).min(axis=0))
        highs.append(joints.reshape(-1, 3).max(axis=0))
    low, high = np.min(lows, axis=0), np.max(highs, axis=0)
    centre = (low + high) / 2
    size = high - low
    extent = max(size[0], size[1], size[2] * 1.9, 1.5)  # room above a raised hand
    bpy.ops.mesh.primitive_plane_add(size=float(max(size[0], size[1]) + 8),
                                     location=(float(centre[0]), float(centre[1]), 0.0))
    sun = bpy.data.objects.new("SINC_sun", bpy.data.lights.new("SINC_sun", 'SUN'))
    sun.rotation_euler = (0.6, 0.2, 0.4)
    scene.collection.objects.link(sun)
    target = bpy.data.objects.new("SINC_camera_target", None)
    target.location = (float(centre[0]), float(centre[1]), float(centre[2]))
    scene.collection.objects.link(target)
    cam = bpy.data.objects.new("SINC_camera", bpy.data.cameras.new("SINC_camera"))
    cam.data.lens = 50
    distance = 1.05 * extent + 1.0
    cam.location = (float(centre[0] + 0.45 * distance), float(centre[1] - distance), float(centre[2] + 0.35 * distance))
    track = cam.constraints.new('TRACK_TO')
    track.target = target
    track.track_axis = 'TRACK_NEGATIVE_Z'
    track.up_axis = 'UP_Y'
    scene.collection.objects.link(cam)
    scene.camera = cam


def _render(scene, path: str, engine: str, resolution) -> str:
    import bpy
    scene.render.resolution_x, scene.render.resolution_y = resolution
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = 'PNG'
    scene.render.filepath = os.path.abspath(path)
    engines = ["BLENDER_WORKBENCH", "CYCLES"] if engine == "auto" else \
        ["BLENDER_WORKBENCH" if engine == "workbench" else "CYCLES"]
    last_error = None
    for name in engines:
        scene.render.engine = name
        if name == "CYCLES":
            scene.cycles.device = 'CPU'
            scene.cycles.samples = 16
            scene.cycles.use_denoising = False
        else:
            scene.display.shading.color_type = 'MATERIAL'
            scene.display.shading.light = 'STUDIO'
        try:
            bpy.ops.render.render(write_still=True)
            if os.path.isfile(scene.render.filepath):
                return name
        except RuntimeError as exc:
            last_error = exc
    raise RuntimeError(f"render failed: {last_error}")


def run(args: argparse.Namespace) -> None:
    import bpy
    addon = _ensure_addon()  # first: an installed add-on brings its own copy of the package
    import sinc
    print(f"sinc batch: add-on {addon.__name__}, sinc from {os.path.dirname(sinc.__file__)}")
    from importlib import import_module
    armature = import_module(addon.__name__ + ".armature")
    generation = import_module(addon.__name__ + ".generation")
    context = bpy.context
    for obj in list(context.scene.objects):  # a fresh scene: no startup cube, camera or light
        bpy.data.objects.remove(obj, do_unlink=True)
    t0 = time.perf_counter()
    if args.motion:
        motions = [sinc.load(path) for path in args.motion]
        text = " + ".join(os.path.splitext(os.path.basename(p))[0] for p in args.motion)
    elif args.timeline:
        entries, options = sinc.load_timeline(args.timeline)
        text, motions = generation.generate_timeline_motions(entries, samples=args.samples,
                                                             seed=options.get("seed", args.seed),
                                                             model_path=args.model,
                                                             foot_lock=not args.no_foot_lock,
                                                             seconds=options.get("seconds"),
                                                             blend_seconds=options.get("blend_seconds"))
    else:
        text, motions = generation.generate_motions(args.action, seconds=args.seconds, samples=args.samples,
                                                    seed=args.seed, method=args.method, model_path=args.model,
                                                    foot_lock=not args.no_foot_lock)
    t1 = time.perf_counter()
    # The batch makes its own scene: by default it takes the motion's rate and range.
    armatures = armature.add_motions(context, motions, text, spacing=args.spacing,
                                     frame_start=None if args.keep_scene_timing else 1,
                                     set_scene_timing=not args.keep_scene_timing, character=args.character)
    t2 = time.perf_counter()
    print(f"sinc batch: {len(motions)} motion(s) '{text}' ({motions[0].frames} frames at {motions[0].fps:g} fps); "
          f"motion {t1 - t0:.2f} s, scene {t2 - t1:.2f} s")
    for path_arg, writer in ((args.npz, "save_npz"), (args.bvh, "save_bvh")):
        if path_arg:
            for motion, path in zip(motions, _per_sample_paths(path_arg, len(motions))):
                getattr(motion, writer)(path)
                print(f"sinc batch: wrote {path}")
    scene = context.scene
    if args.render:
        _stage(scene, armatures, motions)
        scene.frame_set(scene.frame_start + motions[0].frames // 2)
        engine = _render(scene, args.render, args.engine, args.resolution)
        print(f"sinc batch: rendered {args.render} with {engine}")
    bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(args.out), check_existing=False)
    print(f"sinc batch: wrote {args.out}")


def main() -> int:
    try:
        args = parse_args(_argv())
    except SystemExit as exc:
        return int(exc.code or 0)
    try:
        run(args)
    except Exception as exc:  # noqa: BLE001 - the batch reports every failure the same way
        print(f"sinc batch: error: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    code = main()
    if code:
        sys.exit(code)  # Blender keeps running scripts' exit codes only through sys.exit
