"""Headless screenshot of the SINC sidebar panel for the README (needs an X server: Xvfb):

    blender -b --factory-startup --python-expr "import bpy; bpy.ops.wm.save_as_mainfile(filepath='/tmp/empty.blend')"
    xvfb-run -a -s "-screen 0 1600x900x24" blender --factory-startup /tmp/empty.blend \
        --python scripts/screenshot-panel.py -- OUT.png [MOTION...]

(Opening a file skips the splash screen.) Fills the action list, puts the given motion files on armatures, saves a screenshot
of the window and quits.
"""
import glob
import os
import shutil
import struct
import subprocess
import sys

import bpy

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if glob.glob(os.path.join(ROOT, "python", "sinc", "_native*.so")):
    sys.path.insert(0, os.path.join(ROOT, "python"))
ARGS = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
OUT = os.path.abspath(ARGS[0] if ARGS else "sinc-panel.png")
MOTIONS = ARGS[1:]


def setup():
    import addon_utils
    addons = os.path.join(ROOT, "build-bench-addons")
    os.makedirs(addons, exist_ok=True)
    if not os.path.exists(os.path.join(addons, "sinc_blender")):
        os.symlink(os.path.join(ROOT, "addon"), os.path.join(addons, "sinc_blender"))
    sys.path.insert(0, addons)
    bpy.context.preferences.view.show_splash = False
    addon_utils.enable("sinc_blender", default_set=True)
    from sinc_blender import operators
    hide_other_sidebar_tabs()
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    ctx = bpy.context
    for i, path in enumerate(MOTIONS):
        operators.import_to_scene(ctx, path, fps=20)
    s = ctx.scene.sinc
    for text in ("walk in a circle", "wave with the right hand"):
        bpy.ops.sinc.action_add(text=text)
    s.active_action = 1
    s.samples = 3
    s.seconds = 5.0
    ctx.scene.frame_set(40)
    for window in ctx.window_manager.windows:
        for area in window.screen.areas:
            if area.type == 'VIEW_3D':
                space = area.spaces[0]
                space.show_region_ui = True
                space.shading.type = 'SOLID'
                space.shading.color_type = 'MATERIAL'
                for region in area.regions:
                    if region.type == 'WINDOW':
                        with ctx.temp_override(window=window, area=area, region=region):
                            bpy.ops.view3d.view_all(center=False)
    return None


def hide_other_sidebar_tabs():
    """Blender 3.x has no API to pick the sidebar tab (and simulated clicks do not reach it under
    Xvfb), so for the shot the other sidebar panels (Item, Tool, View) are unregistered; the
    sidebar then shows the SINC tab alone. Nothing is saved: this session only takes the picture."""
    for cls in list(bpy.types.Panel.__subclasses__()):
        if getattr(cls, "bl_space_type", "") == 'VIEW_3D' and getattr(cls, "bl_region_type", "") == 'UI' \
                and getattr(cls, "bl_category", "") != "SINC" and not cls.__name__.startswith("SINC_"):
            try:
                bpy.utils.unregister_class(cls)
            except Exception:  # noqa: BLE001 - a subclass that was never registered
                pass


def generate_in_the_ui():
    """Runs the Generate button's path (modal operator + worker thread) when a model exists."""
    import sinc
    path = sinc.default_model_path()
    if path is None or not path.is_file():
        print("no default model: the shot shows the panel only")
        return None
    window = bpy.context.window_manager.windows[0]
    area = next(a for a in window.screen.areas if a.type == 'VIEW_3D')
    region = next(r for r in area.regions if r.type == 'WINDOW')
    with bpy.context.temp_override(window=window, area=area, region=region):
        print("generate (modal):", bpy.ops.sinc.generate('INVOKE_DEFAULT'))
    return None


def frame_all():
    window = bpy.context.window_manager.windows[0]
    for area in window.screen.areas:
        if area.type == 'VIEW_3D':
            region = next(r for r in area.regions if r.type == 'WINDOW')
            with bpy.context.temp_override(window=window, area=area, region=region):
                bpy.ops.view3d.view_all(center=False)
    made = [o.name for o in bpy.data.objects if o.type == 'ARMATURE']
    print("armatures:", made)
    bpy.context.scene.frame_set(40)
    return None


def is_black(path):
    """True when no pixel of the saved file has any colour (alpha aside)."""
    import numpy as np
    image = bpy.data.images.load(path)
    try:
        return float(np.asarray(image.pixels[:], np.float32).reshape(-1, 4)[:, :3].max(initial=0.0)) == 0.0
    finally:
        bpy.data.images.remove(image)


def save_x_screen(path):
    """Blender 4.x under Xvfb (Mesa llvmpipe) saves a black window screenshot, while the X
    server's copy of the screen holds the drawn window: read that with xwd (ZPixmap, 32 bits a
    pixel) and save it through a Blender image."""
    data = subprocess.run(["xwd", "-root", "-silent"], capture_output=True, check=True).stdout
    header = struct.unpack(">25I", data[:100])
    size, width, height, bits, line, colours = header[0], header[4], header[5], header[11], header[12], header[19]
    if bits != 32:
        raise RuntimeError(f"xwd: {bits} bits a pixel, expected 32")
    import numpy as np
    start = size + colours * 12
    pixels = np.frombuffer(data[start:start + line * height], np.uint8).reshape(height, line)[:, :width * 4]
    bgrx = pixels.reshape(height, width, 4)
    rgba = np.ones((height, width, 4), np.float32)
    rgba[..., :3] = bgrx[..., [2, 1, 0]] / 255.0 if header[7] == 0 else bgrx[..., [1, 2, 3]] / 255.0
    image = bpy.data.images.new("sinc-screenshot", width, height)
    image.pixels.foreach_set(rgba[::-1].ravel())  # Blender's rows run bottom-up
    image.filepath_raw = path
    image.file_format = 'PNG'
    image.save()
    bpy.data.images.remove(image)


def shoot():
    window = bpy.context.window_manager.windows[0]
    bpy.ops.wm.redraw_timer(type='DRAW_WIN_SWAP', iterations=1)
    with bpy.context.temp_override(window=window, screen=window.screen):
        bpy.ops.screen.screenshot(filepath=OUT)
    if is_black(OUT) and shutil.which("xwd"):
        print("the window screenshot is black (Blender 4 on Xvfb): taking the X screen instead")
        save_x_screen(OUT)
    print("screenshot:", OUT)
    bpy.ops.wm.quit_blender()
    return None


bpy.app.timers.register(setup, first_interval=0.5)
bpy.app.timers.register(generate_in_the_ui, first_interval=2.0)
bpy.app.timers.register(frame_all, first_interval=float(os.environ.get("SINC_SHOT_DELAY", "8")) - 1.5)
bpy.app.timers.register(shoot, first_interval=float(os.environ.get("SINC_SHOT_DELAY", "8")))
