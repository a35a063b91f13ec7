"""Scene properties of the SINC panel: the action list, generation settings, Compose and
Retarget inputs."""

import bpy
from bpy.props import (BoolProperty, BoolVectorProperty, CollectionProperty, EnumProperty, FloatProperty,
                       IntProperty, PointerProperty, StringProperty)

PART_LABELS = ("Global", "Torso", "L Arm", "R Arm", "L Leg", "R Leg")  # sinc.PART_NAMES order

METHOD_ITEMS = (
    ('SINC', "SINC", "All actions in one text into the model (the paper's method)"),
    ('COMPOSE', "Compose", "Each action alone, then composited by the body parts below"),
    ('SINGLE', "Single text", "Actions joined with 'while' into one text"),
)


def label_action(item) -> None:
    """Fills an action row's parts from the labeler (errors leave them unchanged)."""
    import sinc
    text = item.text.strip()
    if not text:
        return
    try:
        parts = sinc.label_parts(text)
    except sinc.SincError:
        return
    item.parts = [parts[name] >= sinc.PART_THRESHOLD for name in sinc.PART_NAMES]


def _on_text_changed(self, context):
    if self.use_auto_parts:
        label_action(self)


def _on_auto_changed(self, context):
    if self.use_auto_parts:
        label_action(self)


class SINC_PG_action(bpy.types.PropertyGroup):
    text: StringProperty(name="Action", description="One action in plain English, e.g. 'wave with the right hand'",
                         default="", update=_on_text_changed)
    parts: BoolVectorProperty(name="Body parts", description="Body parts this action uses (Compose method)",
                              size=6, default=(False,) * 6)
    use_auto_parts: BoolProperty(name="Auto parts", description="Let the labeler pick the body parts from the text",
                                 default=True, update=_on_auto_changed)
    # Timeline (used when the settings' use_timeline is on)
    # Slider ranges only: the timeline's limits are the core's (sinc.MAX_TIMELINE_SECONDS).
    start: FloatProperty(name="Start", description="When the action starts on the timeline", default=0.0,
                         min=0.0, soft_max=60.0, unit='TIME_ABSOLUTE', subtype='TIME_ABSOLUTE')
    end: FloatProperty(name="End", description="When the action ends on the timeline", default=5.0,
                       min=0.05, soft_max=60.0, unit='TIME_ABSOLUTE', subtype='TIME_ABSOLUTE')
    track: IntProperty(name="Track", description="Timeline track (actions on one track must not overlap)",
                       default=0, min=0, max=15)


def _parts_from_armature_text(obj):
    """The labeler's parts for the text an armature was generated from (None when unknown)."""
    import sinc
    text = obj.get("sinc_text") if obj is not None else None
    if not text or " + " in text or " at the same time" in text:
        return None  # composites and joint texts name several actions: keep the user's choice
    try:
        parts = sinc.label_parts(text)
    except sinc.SincError:
        return None
    return [parts[name] >= sinc.PART_THRESHOLD for name in sinc.PART_NAMES]


def _on_armature_a(self, context):
    parts = _parts_from_armature_text(self.armature_a)
    if parts is not None and any(parts):
        self.parts_a = parts


def _on_armature_b(self, context):
    parts = _parts_from_armature_text(self.armature_b)
    if parts is not None and any(parts):
        self.parts_b = parts


def _is_smpl_armature(self, obj):
    from .armature import is_smpl_armature
    return is_smpl_armature(obj)


def _is_other_armature(self, obj):
    return obj.type == 'ARMATURE' and not obj.get("sinc_smpl")


def _is_curve(self, obj):
    return obj.type == 'CURVE'


class SINC_PG_bone_pick(bpy.types.PropertyGroup):
    """A bone of the target armature picked by hand for an SMPL joint no map found."""
    joint: StringProperty(name="Joint", description="SMPL joint")
    bone: StringProperty(name="Bone", description="The target armature's bone for this joint")


CHARACTER_ITEMS = (
    ('MANNEQUIN', "Mannequin", "Quaternius' skinned CC0 mannequin, driven through the rig retargeting (the SMPL "
                               "armature that holds the motion is hidden)"),
    ('BOXES', "SMPL boxes", "The SMPL armature with a box mannequin coloured by body part"),
    ('ARMATURE', "SMPL armature", "The SMPL armature alone"),
    ('RIG', "My rig", "Retarget onto the Retarget panel's Target armature (one sample)"),
)


class SINC_PG_settings(bpy.types.PropertyGroup):
    actions: CollectionProperty(type=SINC_PG_action)
    active_action: IntProperty(name="Active action", default=0, min=0)
    # Slider ranges only: the limits themselves are the core's (sinc.MAX_GENERATE_SECONDS,
    # MAX_GENERATE_SAMPLES), checked when generating, with an error naming them.
    seconds: FloatProperty(name="Duration", description="Length of the generated motion", default=5.0,
                           min=0.05, soft_min=0.5, soft_max=10.0, unit='TIME_ABSOLUTE', subtype='TIME_ABSOLUTE')
    samples: IntProperty(name="Samples", description="How many different motions to generate (side by side)",
                         default=1, min=1, soft_max=8)
    seed: IntProperty(name="Seed", description="Sampling seed (same seed, same motions)", default=0, min=0)
    method: EnumProperty(name="Method", items=METHOD_ITEMS, default='SINC')
    use_timeline: BoolProperty(name="Timeline",
                               description="Place each action in time (Start/End, track) and generate one "
                                           "continuous motion spanning them all",
                               default=False)
    spacing: FloatProperty(name="Spacing", description="Distance between samples along X", default=1.5,
                           min=0.0, max=20.0, unit='LENGTH')
    use_foot_lock: BoolProperty(name="Foot lock",
                                description="Pin the feet where the model predicts ground contact (leg IK); "
                                            "off shows the model's raw legs",
                                default=True)
    character: EnumProperty(name="Character", items=CHARACTER_ITEMS, default='MANNEQUIN',
                            description="What performs the motion")
    waypoint_collection: PointerProperty(name="Waypoints", description="A collection of Empties the pelvis passes: "
                                         "each at its world location at its first keyframe, that frame its time "
                                         "(from the start frame)", type=bpy.types.Collection)
    target_collection: PointerProperty(name="Targets", description="A collection of Empties a hand or foot "
                                       "holds: each named after its joint (right_wrist, left_wrist, right_ankle, "
                                       "left_ankle, head, e.g. 'right_wrist.001'), held at its world location from its "
                                       "first keyframe to its last", type=bpy.types.Collection)
    path_object: PointerProperty(name="Path", description="A Curve the motion walks along, from its start to its "
                                 "end over the clip (its evaluated points on the ground, world space; samples all "
                                 "follow it)", type=bpy.types.Object, poll=_is_curve)
    # Where a result lands in time. The scene's own rate and range stay unless the user asks:
    # changing a scene's frame rate retimes all of its other animation.
    use_playhead: BoolProperty(name="Start at playhead", description="Key the motion from the current frame "
                                                                     "(off: from Start frame)", default=True)
    start_frame: IntProperty(name="Start frame", description="First keyed frame when not starting at the playhead",
                             default=1)
    use_scene_timing: BoolProperty(name="Set scene frame rate and range",
                                   description="The scene takes the motion's frame rate (20 fps) and its frame range "
                                               "(off: the motion is resampled to the scene's rate and the scene's "
                                               "rate and range stay as they are)",
                                   default=False)
    # Compose panel
    armature_a: PointerProperty(name="Base", description="SMPL armature that provides the base motion",
                                type=bpy.types.Object, poll=_is_smpl_armature, update=_on_armature_a)
    armature_b: PointerProperty(name="Overlay", description="SMPL armature whose body parts are laid over the base",
                                type=bpy.types.Object, poll=_is_smpl_armature, update=_on_armature_b)
    parts_a: BoolVectorProperty(name="Base parts", description="Body parts the base motion provides",
                                size=6, default=(True, True, False, False, True, True))
    parts_b: BoolVectorProperty(name="Overlay parts", description="Body parts taken from the overlay motion",
                                size=6, default=(False, False, False, True, False, False))
    # Retarget panel
    retarget_target: PointerProperty(name="Target", description="The character's armature (Mixamo, Rigify, "
                                     "Unreal, CC_Base, ...) that receives the motion",
                                     type=bpy.types.Object, poll=_is_other_armature)
    retarget_picks: CollectionProperty(type=SINC_PG_bone_pick)


CLASSES = (SINC_PG_action, SINC_PG_bone_pick, SINC_PG_settings)


def register_properties() -> None:
    bpy.types.Scene.sinc = PointerProperty(type=SINC_PG_settings)


def unregister_properties() -> None:
    if hasattr(bpy.types.Scene, "sinc"):
        del bpy.types.Scene.sinc
