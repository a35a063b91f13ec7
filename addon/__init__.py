"""SINC for Blender: generate simultaneous actions ("walk in a circle" + "wave with the right
hand") from text onto an SMPL armature. Sidebar tab "SINC" in the 3D view.

All motion work is done by the `sinc` Python package (native core); this add-on only builds
objects and keys them. Heavy modules are imported inside the operators.
"""
bl_info = {
    "name": "SINC: simultaneous actions from text",
    "author": "SINC for Blender contributors",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > SINC",
    "description": "Text to simultaneous 3D human motion (SINC, ICCV 2023) on an SMPL armature",
    "category": "Animation",
    "doc_url": "",
    "support": "COMMUNITY",
}

import os
import sys


def _use_bundled_sinc() -> None:
    """The installable zip ships the `sinc` package (native module + default model) as the
    sub-package vendor/sinc, imported relatively (extensions may not touch sys.path) and made
    importable as `sinc` for the add-on's modules. In the source tree `sinc` comes from the
    normal Python path."""
    if "sinc" in sys.modules:
        return
    if os.path.isfile(os.path.join(os.path.dirname(__file__), "vendor", "sinc", "__init__.py")):
        import importlib
        sys.modules["sinc"] = importlib.import_module(__name__ + ".vendor.sinc")


_use_bundled_sinc()

if "bpy" in locals():  # "Reload Scripts": pick up edited modules
    import importlib
    for _name in ("props", "prefs", "operators", "panels", "armature", "keyframes", "generation", "retarget"):
        if _name in locals():
            importlib.reload(locals()[_name])

import bpy  # noqa: E402

from . import operators, panels, prefs, props  # noqa: E402

_MODULES = (props, prefs, operators, panels)


def _menu_import(self, context):
    self.layout.operator("sinc.import_motion", text="SINC motion (.npz/.bvh/.amc)")


def register():
    for module in _MODULES:
        for cls in module.CLASSES:
            try:
                bpy.utils.register_class(cls)
            except ValueError:  # already registered: registering twice is harmless
                bpy.utils.unregister_class(cls)
                bpy.utils.register_class(cls)
    props.register_properties()
    bpy.types.TOPBAR_MT_file_import.append(_menu_import)


def unregister():
    bpy.types.TOPBAR_MT_file_import.remove(_menu_import)
    props.unregister_properties()
    for module in reversed(_MODULES):
        for cls in reversed(module.CLASSES):
            if getattr(cls, "is_registered", False):
                bpy.utils.unregister_class(cls)
