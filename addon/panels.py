"""The "SINC" tab in the 3D view's sidebar: Generate, Compose, Export."""
from __future__ import annotations

import bpy

from .props import PART_LABELS


def _draw_parts(layout, owner, prop: str, enabled: bool = True) -> None:
    grid = layout.grid_flow(row_major=True, columns=3, even_columns=True, align=True)
    grid.enabled = enabled
    for i, label in enumerate(PART_LABELS):
        grid.prop(owner, prop, index=i, text=label, toggle=True)


def _draw_pieces(layout, pieces) -> None:
    """Lays (fraction, text-or-None) pieces out left to right in proportion: text pieces as boxed
    bars, None as gaps (nested splits, the only proportional layout the UI API has)."""
    if not pieces:
        return
    total = sum(f for f, _ in pieces)
    fraction, text = pieces[0]
    if len(pieces) == 1 or total <= 0:
        target = layout
    else:
        split = layout.split(factor=max(0.01, min(0.99, fraction / total)), align=True)
        target = split.column(align=True)
        rest = split.column(align=True)
    if text is None:
        target.label(text="")
    else:
        target.box().label(text=text)
    if len(pieces) > 1 and total > 0:
        _draw_pieces(rest, pieces[1:])


def draw_timeline(layout, actions) -> None:
    """The timeline's tracks as bars on a time axis (one row per track)."""
    rows = [a for a in actions if a.text.strip()]
    if not rows:
        return
    total = max(a.end for a in rows)
    box = layout.box()
    box.label(text=f"Timeline: 0 - {total:.1f} s, {len({a.track for a in rows})} track(s)", icon='SEQ_STRIP_DUPLICATE')
    for track in sorted({a.track for a in rows}):
        pieces, cursor = [], 0.0
        for a in sorted((a for a in rows if a.track == track), key=lambda a: a.start):
            if a.start > cursor:
                pieces.append(((a.start - cursor) / total, None))
            pieces.append((max(0.0, min(a.end, total) - max(a.start, cursor)) / total, a.text))
            cursor = max(cursor, a.end)
        if cursor < total:
            pieces.append(((total - cursor) / total, None))
        row = box.row(align=True)
        row.label(text=f"{track}")
        _draw_pieces(row, pieces)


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
            if s.use_timeline:
                row = box.row(align=True)
                row.prop(item, "start")
                row.prop(item, "end")
                row.prop(item, "track")
        layout.prop(s, "use_timeline")
        if s.use_timeline:
            draw_timeline(layout, s.actions)
        col = layout.column(align=True)
        col.enabled = not s.use_timeline  # a timeline's length is its latest end
        col.prop(s, "seconds")
        col = layout.column(align=True)
        col.prop(s, "samples")
        col.prop(s, "seed")
        layout.prop(s, "method")
        layout.prop(s, "spacing")
        layout.prop(s, "use_foot_lock")
        layout.prop(s, "character")
        row = layout.row()
        row.enabled = not s.use_timeline  # a timeline's entries take no path yet
        row.prop(s, "path_object")
        row = layout.row()
        row.enabled = not s.use_timeline
        row.prop(s, "waypoint_collection")
        row = layout.row()
        row.enabled = not s.use_timeline
        row.prop(s, "target_collection")
        row = layout.row(align=True)
        row.prop(s, "use_playhead")
        sub = row.row(align=True)
        sub.enabled = not s.use_playhead
        sub.prop(s, "start_frame", text="")
        layout.prop(s, "use_scene_timing")
        layout.operator("sinc.generate", icon='PLAY')
        layout.operator("sinc.fill_between_keys", icon='KEYFRAME')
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


class SINC_PT_retarget(_SincSidebar, bpy.types.Panel):
    bl_label = "Retarget"
    bl_idname = "SINC_PT_retarget"
    bl_options = {'DEFAULT_CLOSED'}

    def draw(self, context):
        from .armature import is_smpl_armature
        layout = self.layout
        s = context.scene.sinc
        obj = context.active_object
        layout.label(text=f"Motion: {obj.name}" if is_smpl_armature(obj) else "Make a SINC armature active",
                     icon='ARMATURE_DATA')
        layout.prop(s, "retarget_target")
        target = s.retarget_target
        if s.retarget_picks and target is not None:
            box = layout.box()
            box.label(text="Bones no map found: pick them")
            for pick in s.retarget_picks:
                box.prop_search(pick, "bone", target.data, "bones", text=pick.joint)
        row = layout.row()
        row.enabled = is_smpl_armature(obj)
        row.operator("sinc.retarget", icon='MOD_ARMATURE')


CLASSES = (SINC_UL_actions, SINC_PT_generate, SINC_PT_compose, SINC_PT_export, SINC_PT_retarget)
