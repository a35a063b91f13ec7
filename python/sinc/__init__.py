"""SINC: text to simultaneous 3D human motion (ICCV 2023), as a Python package.

The native core (C++17, LibTorch) does the work; this package re-exports it with paths,
defaults and type hints. ``sinc`` never imports ``bpy``: the Blender add-on builds on it.

    import sinc
    motions = sinc.generate(["walk in a circle", "wave with the right hand"], seconds=5)
    motions[0].save_bvh("walk_and_wave.bvh")
    sinc.label_parts("wave with the right hand")   # {'global': 0.05, ..., 'right_arm': 0.95, ...}
"""
from ._paths import export_models_dir as _export_models_dir

_export_models_dir()  # before the native module reads SINC_MODELS_DIR

from . import _native  # noqa: E402
from ._native import (  # noqa: E402,F401
    Motion, SincError, forward_kinematics, joint_names, joint_parents, part_names, part_joints,
    rest_offsets, rest_positions, resample, canonicalize, motion_to_features, features_to_motion,
    join_actions, gerund, gerund_phrase, armature_rest_heads, armature_bone_lengths, armature_channels,
    motion_from_armature_channels, mannequin_mesh, log_to_python, axis_angle_to_matrix, axis_angle_to_quat,
    quat_to_axis_angle, gait_figures, facing_headings, foot_contact_labels, foot_lock, looped_gait, bent_onto_circle, straightened, mirrored, mirrored_text,
    amplitude_scaled, delayed_start, dataset_clips,
)
from .api import (  # noqa: E402,F401
    SincWarning, PART_NAMES, JOINT_NAMES, METHODS, load, load_npz, load_bvh, load_amc, label_parts, involved_parts,
    PART_THRESHOLD,
    compose, load_model, default_model_path, generate, reconstruct, write_png_strip,
)

from .character import default_character_path, load_character, pose_character, write_gltf  # noqa: E402,F401
from .control import follow_path, follow_waypoints, hold_key_poses, hold_targets, path_fit  # noqa: E402,F401
from .retarget import retarget_to_rig, rig_map_names, skeleton_rig, closest_rig_map  # noqa: E402,F401
from .timeline import generate_timeline, load_timeline, write_timeline_strip  # noqa: E402,F401

__version__ = "0.1.0"
