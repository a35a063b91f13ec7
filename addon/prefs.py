"""Add-on preferences: which model to use and how many CPU threads it may take."""

import bpy
from bpy.props import IntProperty, StringProperty

ADDON_ID = __package__


class SINC_AP_preferences(bpy.types.AddonPreferences):
    bl_idname = ADDON_ID

    model_path: StringProperty(name="Model", subtype='FILE_PATH', default="",
                               description="Model checkpoint (model.sinc); empty = the shipped default model")
    threads: IntProperty(name="Threads", default=1, min=1, max=64, soft_max=16,
                         description="CPU threads for the model (1 is usually fastest)")

    def draw(self, context):
        layout = self.layout
        layout.prop(self, "model_path")
        layout.prop(self, "threads")
        import sinc
        path = self.model_path or sinc.default_model_path()
        layout.label(text=f"Using: {path or 'no default model found'}")


def preferences(context):
    """The add-on's preferences, or None when not registered under ADDON_ID (e.g. in scripts)."""
    addon = context.preferences.addons.get(ADDON_ID)
    return addon.preferences if addon else None


CLASSES = (SINC_AP_preferences,)
