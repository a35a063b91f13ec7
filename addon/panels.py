"""The "SINC" tab in the 3D view's sidebar: Generate, Compose, Export."""
from __future__ import annotations

import bpy

from .props import PART_LABELS


def _draw_parts(layout, owner, prop: str, enabled: bool = True) -> None:
    grid = layout.grid_flow(row_major=True, columns=3, even_columns=True, align=True)
    grid.enabled = enabled
    for i, label in enumerate(PART_LABELS):
        grid.prop(owner, prop, index=i, text=label, toggle=True)


class SINC_UL_actions(bpy.types.UIList):
    """One row per action: its text, and a pin that is open while the labeler picks its parts."""

    def draw_item(self, context, layout, data, item, icon, active_data, active_propname, index):
        row = layout.row(align=True)
        row.prop(item, "text", text="", emboss=False, icon='ARMATURE_DATA')
        row.prop(item, "use_auto_parts", text="", icon='UNPINNED' if item.use_auto_parts else 'PINNED', emboss=False)


class _SincSidebar:
    """Where every SINC panel lives: the 3D view's sidebar, tab "SINC"."""
    bl_space_type = 'VIEW_3D'
    bl_region_type = 'UI'
    bl_category = "SINC"


class SINC_PT_generate(_SincSidebar, bpy.types.Panel):
    bl_label = "Generate"
    bl_idname = "SINC_PT_generate"

    def draw(self, context):
        layout = self.layout
        s = context.scene.sinc
        row = layout.row()
        row.template_list("SINC_UL_actions", "", s, "actions", s, "active_action", rows=3)
        col = row.column(align=True)
        col.operator("sinc.action_add", icon='ADD', text="")
        col.operator("sinc.action_remove", icon='REMOVE', text="")
        col.separator()
        col.operator("sinc.action_relabel", icon='FILE_REFRESH', text="")
        if 0 <= s.active_action < len(s.actions):
            item = s.actions[s.active_action]
            box = layout.box()
            box.label(text="Body parts (auto)" if item.use_auto_parts else "Body parts (yours)")
            _draw_parts(box, item, "parts", enabled=not item.use_auto_parts)
        col = layout.column(align=True)
        col.prop(s, "seconds")
        col.prop(s, "samples")
        col.prop(s, "seed")
        layout.prop(s, "method")
        layout.prop(s, "spacing")
        layout.prop(s, "use_foot_lock")
        layout.prop(s, "use_mannequin")
        layout.operator("sinc.generate", icon='PLAY')
        layout.operator("sinc.import_motion", icon='IMPORT')


class SINC_PT_compose(_SincSidebar, bpy.types.Panel):
    bl_label = "Compose"
    bl_idname = "SINC_PT_compose"
    bl_options = {'DEFAULT_CLOSED'}

    def draw(self, context):
        layout = self.layout
        s = context.scene.sinc
        layout.prop(s, "armature_a")
        _draw_parts(layout, s, "parts_a")
        layout.prop(s, "armature_b")
        _draw_parts(layout, s, "parts_b")
        row = layout.row()
        row.enabled = s.armature_a is not None and s.armature_b is not None
        row.operator("sinc.compose", icon='MOD_ARMATURE')


class SINC_PT_export(_SincSidebar, bpy.types.Panel):
    bl_label = "Export"
    bl_idname = "SINC_PT_export"
    bl_options = {'DEFAULT_CLOSED'}

    def draw(self, context):
        layout = self.layout
        obj = context.active_object
        layout.label(text=f"Active: {obj.name}" if obj else "Select an SMPL armature")
        col = layout.column(align=True)
        for fmt, label in (('NPZ', "AMASS .npz"), ('BVH', "BVH"), ('FBX', "FBX"), ('GLTF', "glTF")):
            col.operator("sinc.export", text=label).file_format = fmt


CLASSES = (SINC_UL_actions, SINC_PT_generate, SINC_PT_compose, SINC_PT_export)
