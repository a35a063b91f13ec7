"""Operators: thin wrappers that read properties, call a module-level function, report.

The functions (generate_to_scene, import_to_scene, compose_to_scene, export_armature) work
without the operators, so scripts, batch.py and the tests call them directly.
"""

import threading
import time

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, StringProperty
from bpy_extras.io_utils import ImportHelper

from . import fill, prefs

METHOD_IDS = {'SINC': "sinc", 'COMPOSE': "compose", 'SINGLE': "single"}
EXPORT_EXTENSIONS = {'NPZ': ".npz", 'BVH': ".bvh", 'FBX': ".fbx", 'GLTF': ".glb"}


# ---- plain functions ----------------------------------------------------------------------

def preferred_model_path(context):
    """The model file the add-on's preferences name (absolute), or None for the shipped default."""
    p = prefs.preferences(context)
    return bpy.path.abspath(p.model_path) if p and p.model_path else None


def generate_settings(context) -> dict:
    """The panel's settings as keywords of generation.generate_motions (or, with the timeline on,
    of generation.generate_timeline_motions under the key "timeline")."""
    s = context.scene.sinc
    p = prefs.preferences(context)
    rows = [a for a in s.actions if a.text.strip()]
    if s.use_timeline:
        from . import generation
        entries = generation.timeline_entries([a.text for a in rows], [tuple(a.parts) for a in rows],
                                              [(a.start, a.end, a.track) for a in rows],
                                              [a.use_auto_parts for a in rows])
        return dict(timeline=entries, samples=s.samples, seed=s.seed, foot_lock=s.use_foot_lock,
                    model_path=preferred_model_path(context),
                    threads=(p.threads if p else None))
    return dict(actions=[a.text for a in rows], parts=[tuple(a.parts) for a in rows], seconds=s.seconds,
                samples=s.samples, seed=s.seed, method=METHOD_IDS[s.method], foot_lock=s.use_foot_lock,
                model_path=preferred_model_path(context),
                threads=(p.threads if p else None), path=curve_path(context, s.path_object),
                waypoints=empty_waypoints(context, s.waypoint_collection, start_frame(context)),
                targets=empty_targets(context, s.target_collection, start_frame(context)))


def start_frame(context) -> int:
    """The frame a result starts on: the playhead, or the panel's Start frame."""
    s = context.scene.sinc
    return context.scene.frame_current if s.use_playhead else s.start_frame


def _keyed_empties(context, collection, what: str, hint: str) -> list:
    """[(Empty, its keyed frames, its world location at its first keyframe)] of a collection; a
    SincError naming `what` for an Empty without keys (`hint` says what its keys mean) or a
    collection without Empties. The scene's frame is restored."""
    import sinc
    from . import keyframes
    scene = context.scene
    found = []
    current = scene.frame_current
    try:
        for obj in collection.all_objects:
            if obj.type != 'EMPTY':
                continue
            frames = keyframes.keyed_frames(obj)
            if not frames:
                raise sinc.SincError(f"{what}: Empty '{obj.name}' has no keyframe ({hint})")
            scene.frame_set(int(round(frames[0])))
            found.append((obj, frames, obj.matrix_world.translation.copy()))
    finally:
        scene.frame_set(current)
    if not found:
        raise sinc.SincError(f"{what}: collection '{collection.name}' holds no Empty")
    return found


def empty_waypoints(context, collection, start_frame: int):
    """The Empties of a collection as waypoints [{"time", "position"}], in time order: each at its
    world location at its first keyframe, time = (that frame - start_frame) / the scene's rate.
    None without a collection."""
    from . import keyframes
    if collection is None:
        return None
    rate = keyframes.scene_rate(context.scene)
    found = [{"time": (frames[0] - start_frame) / rate, "position": [at.x, at.y]}
             for _obj, frames, at in _keyed_empties(context, collection, "waypoints", "its keyed frame is its time")]
    return sorted(found, key=lambda w: w["time"])


TARGET_JOINTS = ("left_wrist", "right_wrist", "left_ankle", "right_ankle", "head")


def empty_targets(context, collection, start_frame: int):
    """The Empties of a collection as targets [{"joint", "start", "end", "position"}]: the joint
    its name starts with, held at its world location at its first keyframe from that frame to its
    last (times from start_frame, the scene's rate). None without a collection."""
    import sinc
    from . import keyframes
    if collection is None:
        return None
    rate = keyframes.scene_rate(context.scene)
    out = []
    for obj in collection.all_objects:  # named joints first: a clear error before any frame change
        if obj.type == 'EMPTY' and not any(obj.name.lower().startswith(j) for j in TARGET_JOINTS):
            raise sinc.SincError(f"targets: Empty '{obj.name}' names no joint (start its name with one of "
                                 f"{', '.join(TARGET_JOINTS)})")
    for obj, frames, at in _keyed_empties(context, collection, "targets", "its keyed frames are the range"):
        joint = next(j for j in TARGET_JOINTS if obj.name.lower().startswith(j))
        out.append({"joint": joint, "start": (frames[0] - start_frame) / rate, "end": (frames[-1] - start_frame) / rate,
                    "position": [at.x, at.y, at.z]})
    return out


def curve_path(context, obj):
    """A Curve object's evaluated points on the ground, world space, in the curve's order
    ([[x, y], ...]), or None without one."""
    if obj is None:
        return None
    evaluated = obj.evaluated_get(context.evaluated_depsgraph_get())
    mesh = evaluated.to_mesh()
    try:
        points = [tuple(obj.matrix_world @ v.co)[:2] for v in mesh.vertices]
    finally:
        evaluated.to_mesh_clear()
    # consecutive duplicates (a spline's joins) are one point
    return [list(p) for i, p in enumerate(points) if i == 0 or p != points[i - 1]]


CHARACTER_IDS = {'MANNEQUIN': "mannequin", 'BOXES': "boxes", 'ARMATURE': "none", 'RIG': "none"}


def placement(context) -> dict:
    """Where the panel puts a result in time and what performs it, as keywords of
    armature.add_motions: from the playhead (or its Start frame), at the scene's frame rate unless
    "Set scene timing" is on, on the chosen character."""
    s = context.scene.sinc
    return dict(frame_start=None if s.use_playhead else s.start_frame, set_scene_timing=s.use_scene_timing,
                character=CHARACTER_IDS[s.character])


def add_to_scene(context, motions, text: str, **place):
    """armature.add_motions with the panel's spacing, then, for the "My rig" character, the
    motion retargeted onto the Retarget panel's target. Returns the SMPL armatures."""
    import sinc
    from . import armature, retarget
    s = context.scene.sinc
    if s.character == 'RIG':
        if s.retarget_target is None:
            raise sinc.SincError("character 'My rig': pick the Target armature in the Retarget panel first")
        if len(motions) != 1:
            raise sinc.SincError(f"character 'My rig': one rig takes one motion; set Samples to 1 (it is {len(motions)})")
    # Samples following a path stay on it, not side by side.
    placed = s.path_object is not None or s.waypoint_collection is not None or s.target_collection is not None
    spacing = 0.0 if placed and not s.use_timeline else s.spacing
    armatures = armature.add_motions(context, motions, text, spacing=spacing, **place)
    if s.character == 'RIG':
        try:
            retarget.retarget_to_armature(context, armatures[0], s.retarget_target)
        except Exception:
            collections = list(armatures[0].users_collection)
            armature.remove_objects(armatures)
            for c in collections:
                if c.name != "Scene Collection" and not c.objects:
                    bpy.data.collections.remove(c)
            raise
        armatures[0].hide_set(True)
    return armatures


def run_generation(settings: dict):
    """(text, motions) for generate_settings()'s keywords: a timeline or simultaneous actions."""
    from . import generation
    settings = dict(settings)
    entries = settings.pop("timeline", None)
    if entries is not None:
        return generation.generate_timeline_motions(entries, **settings)
    return generation.generate_motions(**settings)


def unknown_words_warning(motions):
    """The warning for words the model skipped (sinc.generate's ``unknown_words``) and for actions
    outside its repertoire (``outside_repertoire``), or None."""
    words = getattr(motions[0], "unknown_words", None) if motions else None
    outside = getattr(motions[0], "outside_repertoire", None) if motions else None
    parts = []
    if words:
        parts.append(f"unknown words skipped: {', '.join(words)}")
    for o in outside or []:
        parts.append(f"'{o['text']}': {', '.join(o['outside'])} outside the model's repertoire, "
                     f"nearest it knows: {'; '.join(o['nearest'])}")
    return "SINC: " + " | ".join(parts) if parts else None


def generate_to_scene(context, *, spacing=1.5, with_mesh=True, report=None, frame_start=None,
                      set_scene_timing=False, character="boxes", **settings):
    """Generates and adds one keyed SMPL armature per sample (placed, and with the character,
    as armature.add_motions says). Returns the armatures. report(levels, message), e.g. an
    operator's, gets the unknown-words warning."""
    from . import armature
    text, motions = run_generation(settings)
    warning = unknown_words_warning(motions)
    if warning and report:
        report({'WARNING'}, warning)
    return armature.add_motions(context, motions, text, spacing=spacing, with_mesh=with_mesh,
                                frame_start=frame_start, set_scene_timing=set_scene_timing, character=character)


def import_to_scene(context, filepath: str, *, fps: float = 0.0, with_mesh: bool = True, frame_start=None,
                    set_scene_timing: bool = False):
    """Loads a motion file (.npz, .bvh, .amc) onto a new SMPL armature (placed as
    armature.add_motions says). Returns the armature."""
    import os
    import sinc
    from . import armature
    path = bpy.path.abspath(filepath)
    ext = os.path.splitext(path)[1].lower()
    if ext == ".bvh":
        motion = sinc.load_bvh(path, fps or None)
    elif ext == ".amc":
        motion = sinc.load_amc(path, fps=fps or None)
    elif ext == ".npz":
        motion = sinc.load_npz(path)
        if fps:
            motion = motion.resample(fps)
    else:
        raise sinc.SincError(f"{path}: unsupported motion file (use .npz, .bvh or .amc)")
    name = os.path.splitext(os.path.basename(path))[0]
    return armature.add_motions(context, [motion], name, with_mesh=with_mesh, frame_start=frame_start,
                                set_scene_timing=set_scene_timing)[0]


def compose_to_scene(context, base, overlay, parts_base, parts_overlay, *, with_mesh=True):
    """Composites the motions keyed on two SMPL armatures by body parts into a new armature."""
    import sinc
    from . import armature, keyframes
    for obj, what in ((base, "base"), (overlay, "overlay")):
        if not armature.is_smpl_armature(obj):
            raise sinc.SincError(f"{what}: pick an SMPL armature made by SINC")
    motion_a = keyframes.read_motion(base, float(base.get("sinc_fps", context.scene.render.fps)))
    motion_b = keyframes.read_motion(overlay, float(overlay.get("sinc_fps", context.scene.render.fps)))
    named = lambda flags: {n: bool(v) for n, v in zip(sinc.PART_NAMES, flags)}  # noqa: E731
    result = sinc.compose(motion_a, motion_b, named(parts_base), named(parts_overlay))
    text = f"{base.get('sinc_text', base.name)} + {overlay.get('sinc_text', overlay.name)}"
    # Where the base starts, at the rate it was keyed at (its sinc_fps: no resampling).
    return armature.add_motions(context, [result], text, with_mesh=with_mesh, frame_start=keyframes.first_frame(base),
                                set_scene_timing=False)[0]


def export_armature(context, obj, filepath: str, file_format: str) -> str:
    """Writes an SMPL armature's motion: NPZ/BVH by sinc, FBX/glTF by Blender. Returns the path."""
    import sinc
    from . import armature, keyframes
    if not armature.is_smpl_armature(obj):
        raise sinc.SincError("export: select an SMPL armature made by SINC")
    path = bpy.path.abspath(filepath)
    ext = EXPORT_EXTENSIONS[file_format]
    if not path.lower().endswith(ext):
        path += ext
    if file_format in ('NPZ', 'BVH'):
        motion = keyframes.read_motion(obj, float(obj.get("sinc_fps", context.scene.render.fps)))
        (motion.save_npz if file_format == 'NPZ' else motion.save_bvh)(path)
        return path
    for other in context.view_layer.objects:
        other.select_set(False)
    obj.select_set(True)
    for child in obj.children:
        child.select_set(True)
    context.view_layer.objects.active = obj
    if file_format == 'FBX':
        result = bpy.ops.export_scene.fbx(filepath=path, use_selection=True, add_leaf_bones=False,
                                          bake_anim=True, object_types={'ARMATURE', 'MESH'})
    else:
        result = bpy.ops.export_scene.gltf(filepath=path, use_selection=True, export_format='GLB')
    if 'FINISHED' not in result:
        raise sinc.SincError(f"export to {path} failed")
    return path


def _error_text(exc: Exception) -> str:
    return str(exc) or exc.__class__.__name__


def _reported(op, work, done):
    """Runs work() for an operator: the errors a user can cause (bad input, files, the core's
    SincError) become an ERROR report and CANCELLED; otherwise done(result) is the INFO report."""
    import sinc
    try:
        result = work()
    except (sinc.SincError, ValueError, RuntimeError, OSError) as exc:
        op.report({'ERROR'}, _error_text(exc))
        return {'CANCELLED'}
    op.report({'INFO'}, done(result))
    return {'FINISHED'}


# ---- operators ----------------------------------------------------------------------------

class SINC_OT_action_add(bpy.types.Operator):
    """Add an action row"""
    bl_idname = "sinc.action_add"
    bl_label = "Add Action"
    bl_options = {'REGISTER', 'UNDO'}

    text: StringProperty(name="Text", default="")

    def execute(self, context):
        s = context.scene.sinc
        item = s.actions.add()
        item.text = self.text
        s.active_action = len(s.actions) - 1
        return {'FINISHED'}


class SINC_OT_action_remove(bpy.types.Operator):
    """Remove the selected action row"""
    bl_idname = "sinc.action_remove"
    bl_label = "Remove Action"
    bl_options = {'REGISTER', 'UNDO'}

    @classmethod
    def poll(cls, context):
        return len(context.scene.sinc.actions) > 0

    def execute(self, context):
        s = context.scene.sinc
        s.actions.remove(s.active_action)
        s.active_action = max(0, min(s.active_action, len(s.actions) - 1))
        return {'FINISHED'}


class SINC_OT_action_relabel(bpy.types.Operator):
    """Let the labeler pick the body parts of the selected action again"""
    bl_idname = "sinc.action_relabel"
    bl_label = "Label Parts"
    bl_options = {'REGISTER', 'UNDO'}

    @classmethod
    def poll(cls, context):
        s = context.scene.sinc
        return 0 <= s.active_action < len(s.actions)

    def execute(self, context):
        from .props import label_action
        item = context.scene.sinc.actions[context.scene.sinc.active_action]
        item.use_auto_parts = True
        label_action(item)
        return {'FINISHED'}


class _ThreadedWork:
    """Operator mixin: work() runs in a thread (the native work releases the GIL) while the status
    bar shows `status` and the seconds; Esc drops the result; work_done(context, value) makes the
    scene changes on the main thread and returns the INFO report. In the background (batch,
    tests) execute() runs instead."""
    _thread = None
    _timer = None

    def start_work(self, context, event, work, status: str):
        if bpy.app.background:
            return self.execute(context)
        self._result = {}
        self._status = status
        self._started = time.monotonic()

        def run(out=self._result):
            try:
                out["value"] = work()
            except Exception as exc:  # noqa: BLE001 - handed to the main thread
                out["error"] = exc

        self._thread = threading.Thread(target=run, name="sinc-" + self.bl_idname.split(".")[-1], daemon=True)
        self._thread.start()
        wm = context.window_manager
        self._timer = wm.event_timer_add(0.1, window=context.window)
        wm.modal_handler_add(self)
        return {'RUNNING_MODAL'}

    def _finish(self, context):
        context.window_manager.event_timer_remove(self._timer)
        context.workspace.status_text_set(None)

    def modal(self, context, event):
        if event.type == 'ESC':
            self._finish(context)
            self.report({'WARNING'}, "SINC: cancelled (the result will be dropped)")
            return {'CANCELLED'}
        if event.type != 'TIMER':
            return {'PASS_THROUGH'}
        if self._thread.is_alive():
            context.workspace.status_text_set(
                f"SINC: {self._status} ... {time.monotonic() - self._started:.1f} s (Esc to cancel)")
            return {'RUNNING_MODAL'}
        self._finish(context)
        if "error" in self._result:
            self.report({'ERROR'}, _error_text(self._result["error"]))
            return {'CANCELLED'}
        try:
            message = self.work_done(context, self._result["value"])
        except Exception as exc:  # noqa: BLE001 - work_done cleans up after itself
            self.report({'ERROR'}, _error_text(exc))
            return {'CANCELLED'}
        self.report({'INFO'}, message)
        return {'FINISHED'}


class SINC_OT_generate(_ThreadedWork, bpy.types.Operator):
    """Generate motions for the listed actions onto new SMPL armatures"""
    bl_idname = "sinc.generate"
    bl_label = "Generate"
    bl_options = {'REGISTER', 'UNDO'}

    def execute(self, context):
        return _reported(self, lambda: self._add(context, *run_generation(generate_settings(context))),
                         lambda armatures: f"SINC: {len(armatures)} motion(s) generated")

    def _add(self, context, text, motions):
        warning = unknown_words_warning(motions)
        if warning:
            self.report({'WARNING'}, warning)
        return add_to_scene(context, motions, text, **placement(context))

    def invoke(self, context, event):
        try:
            self._settings = generate_settings(context)
        except Exception as exc:  # noqa: BLE001 - reported to the user
            self.report({'ERROR'}, _error_text(exc))
            return {'CANCELLED'}
        seconds = 'timeline' if 'timeline' in self._settings else format(self._settings['seconds'], '.1f') + ' s'
        return self.start_work(context, event, lambda settings=self._settings: run_generation(settings),
                               f"generating {self._settings['samples']} x {seconds}")

    def work_done(self, context, value):
        text, motions = value
        self._add(context, text, motions)
        return f"SINC: {len(motions)} motion(s) in {time.monotonic() - self._started:.1f} s"


class SINC_OT_import_motion(bpy.types.Operator, ImportHelper):
    """Load a motion file (.npz, .bvh, .amc) onto a new SMPL armature"""
    bl_idname = "sinc.import_motion"
    bl_label = "Import Motion"
    bl_options = {'REGISTER', 'UNDO'}

    filter_glob: StringProperty(default="*.npz;*.bvh;*.amc", options={'HIDDEN'})
    fps: FloatProperty(name="Frame rate", description="Read the file at this rate (0 keeps the file's)",
                       default=0.0, min=0.0, max=240.0)
    # As Blender's own BVH importer (update_scene_fps / update_scene_duration, off by default).
    use_scene_timing: BoolProperty(name="Set scene frame rate and range",
                                   description="The scene takes the motion's frame rate and range (off: the motion "
                                               "is resampled to the scene's rate and keyed from the playhead)",
                                   default=False)

    def execute(self, context):
        return _reported(self, lambda: import_to_scene(context, self.filepath, fps=self.fps,
                                                       with_mesh=context.scene.sinc.character == 'BOXES',
                                                       set_scene_timing=self.use_scene_timing),
                         lambda obj: f"SINC: imported '{obj.name}'")


class SINC_OT_compose(bpy.types.Operator):
    """Composite the motions of two SMPL armatures by body parts into a new armature"""
    bl_idname = "sinc.compose"
    bl_label = "Compose"
    bl_options = {'REGISTER', 'UNDO'}

    def execute(self, context):
        s = context.scene.sinc
        return _reported(self, lambda: compose_to_scene(context, s.armature_a, s.armature_b, tuple(s.parts_a),
                                                        tuple(s.parts_b), with_mesh=s.character == 'BOXES'),
                         lambda obj: f"SINC: composed '{obj.name}'")


class SINC_OT_export(bpy.types.Operator):
    """Export the active SMPL armature's motion"""
    bl_idname = "sinc.export"
    bl_label = "Export Motion"

    filepath: StringProperty(subtype='FILE_PATH', default="")
    file_format: EnumProperty(name="Format", items=(
        ('NPZ', "AMASS .npz", "SMPL poses + trans (sinc writer)"),
        ('BVH', "BVH", "SMPL skeleton, root translation only (sinc writer)"),
        ('FBX', "FBX", "Blender's FBX exporter (armature + mannequin)"),
        ('GLTF', "glTF (.glb)", "Blender's glTF exporter (armature + mannequin)"),
    ), default='NPZ')

    @classmethod
    def poll(cls, context):
        from .armature import is_smpl_armature
        return is_smpl_armature(context.active_object)

    def invoke(self, context, event):
        if not self.filepath:
            self.filepath = bpy.path.clean_name(context.active_object.name) + EXPORT_EXTENSIONS[self.file_format]
        context.window_manager.fileselect_add(self)
        return {'RUNNING_MODAL'}

    def execute(self, context):
        return _reported(self, lambda: export_armature(context, context.active_object, self.filepath, self.file_format),
                         lambda path: f"SINC: wrote {path}")


class SINC_OT_retarget(bpy.types.Operator):
    """Put the active SINC armature's motion on the target armature (Mixamo, Rigify, Unreal, CC_Base, SMPL-X, ...)"""
    bl_idname = "sinc.retarget"
    bl_label = "Retarget to Selected Armature"
    bl_options = {'REGISTER', 'UNDO'}

    def execute(self, context):
        import sinc
        from . import retarget
        s = context.scene.sinc
        source = context.active_object
        target = s.retarget_target or next(
            (o for o in context.selected_objects if o != source and o.type == 'ARMATURE'), None)
        overrides = {p.joint: p.bone for p in s.retarget_picks if p.bone}
        try:
            action, result = retarget.retarget_to_armature(context, source, target, overrides)
        except (sinc.SincError, ValueError, RuntimeError) as exc:
            if target is not None and target.type == 'ARMATURE':
                offer_bone_picks(s, target)
            self.report({'ERROR'}, _error_text(exc))
            return {'CANCELLED'}
        self.report({'INFO'}, f"SINC: '{action.name}' on '{target.name}' ({result['map']} map, "
                              f"{len(result['bones'])} bones, scale {result['scale']:.2f})")
        return {'FINISHED'}


class SINC_OT_fill_between_keys(_ThreadedWork, bpy.types.Operator):
    """Fill the selected armature's motion between the keyframes around the playhead with the listed actions (the poses at both keys are kept; on your own rig through the retargeting's bone map)"""
    bl_idname = "sinc.fill_between_keys"
    bl_label = "Fill Between Keys"
    bl_options = {'REGISTER', 'UNDO'}

    @classmethod
    def poll(cls, context):
        return context.active_object is not None and context.active_object.type == 'ARMATURE'

    def _request(self, context):
        s = context.scene.sinc
        return fill.fill_request(context, context.active_object, [a.text for a in s.actions], seed=s.seed,
                                 model_path=preferred_model_path(context),
                                 overrides={p.joint: p.bone for p in s.retarget_picks if p.bone})

    def execute(self, context):
        def work():
            request = self._request(context)
            return fill.write_fill(context.active_object, request, fill.fill_channels(request))
        return _reported(self, work, lambda n: f"SINC: {n} frames filled between the keys")

    def invoke(self, context, event):
        try:
            self._fill = self._request(context)
        except Exception as exc:  # noqa: BLE001 - reported to the user
            self.report({'ERROR'}, _error_text(exc))
            return {'CANCELLED'}
        self._object = context.active_object
        return self.start_work(context, event, lambda request=self._fill: fill.fill_channels(request),
                               f"filling frames {self._fill['a']}-{self._fill['b']}")

    def work_done(self, context, channels):
        n = fill.write_fill(self._object, self._fill, channels)
        return f"SINC: {n} frames filled between the keys in {time.monotonic() - self._started:.1f} s"


def offer_bone_picks(settings, target) -> None:
    """Rows in the Retarget panel for the SMPL joints no map found on `target` (picked bones kept)."""
    import sinc
    _, required, missing = sinc.closest_rig_map([b.name for b in target.data.bones])
    picked = {p.joint: p.bone for p in settings.retarget_picks}
    settings.retarget_picks.clear()
    for joint in missing:
        if joint not in required and not picked.get(joint):
            continue
        row = settings.retarget_picks.add()
        row.joint, row.bone = joint, picked.get(joint, "")


CLASSES = (SINC_OT_action_add, SINC_OT_action_remove, SINC_OT_action_relabel, SINC_OT_generate,
           SINC_OT_fill_between_keys, SINC_OT_import_motion, SINC_OT_compose, SINC_OT_export, SINC_OT_retarget)
