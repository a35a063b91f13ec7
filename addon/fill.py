"""Fill Between Keys: an armature's motion between two of its keyframes, generated from the listed
actions with its poses at both keys as world key poses (``sinc.generate(keys=...)``: the model's
latent is fitted to them). On a SINC SMPL armature the poses are its joints. On the user's own
rig (Mixamo, Rigify, ... : the retarget's bone maps) they are its mapped bones' heads, brought to
SMPL's size and facing, and the in-between is retargeted back onto the rig. Either way the keyed
channels are blended onto the armature's own values at both keys, so those poses stay exact and
nothing jumps where the fill begins and ends.
"""
from __future__ import annotations

import math

import numpy as np

# Height of the SMPL foot joints over the floor in standing motion (m): where the rig's lowest
# rest bone head (its toes) puts SMPL's floor.
_SMPL_TOE_HEIGHT = 0.03


def keys_around(obj, frame: int):
    """The keyed frames (a, b) of an armature around `frame`: the last key at or before it and the
    next one after that. SincError when there is no such pair."""
    import sinc
    from . import keyframes
    frames = keyframes.keyed_frames(obj)
    before = [f for f in frames if f <= frame + 1e-6]
    after = [f for f in frames if before and f > before[-1] + 0.5]
    if not before or not after:
        raise sinc.SincError(f"fill between keys: put the playhead between two keyframes of '{obj.name}' "
                             f"(it is at {frame}; keys at {', '.join(str(int(f)) for f in frames[:8]) or 'none'})")
    return int(round(before[-1])), int(round(after[0]))


def _smpl_joints(obj) -> list:
    """An SMPL armature's 22 joint positions in the current frame (bone heads in the armature's
    own space: the coordinates its keyed motion has)."""
    import sinc
    return [list(obj.pose.bones[name].head) for name in sinc.JOINT_NAMES[:22]]


class _RigPose:
    """Reads a user's rig as SMPL joints: each SMPL joint at its mapped bone's head (world,
    metres), turned by the rig's facing and divided by its size (the retarget's own figures), on
    SMPL's floor; a joint without a bone sits at its parent's."""

    def __init__(self, obj, rig: dict, probe: dict):
        import sinc
        self.obj, self.bones = obj, probe["bones"]
        self.scale = float(probe["scale"])
        f = -math.radians(float(probe["facing_deg"]))
        self.unturn = np.array([[math.cos(f), -math.sin(f), 0], [math.sin(f), math.cos(f), 0], [0, 0, 1]])
        world = np.array(obj.matrix_world, dtype=np.float64)
        rest = np.asarray(rig["heads"], np.float64) @ world[:3, :3].T + world[:3, 3]
        self.floor = float(rest[:, 2].min())
        self.parents = sinc.joint_parents()

    def joints(self) -> list:
        import sinc
        out = []
        for j, name in enumerate(sinc.JOINT_NAMES[:22]):
            bone = self.bones.get(name)
            if bone is None:
                out.append(list(out[self.parents[j]]) if j else [0.0, 0.0, 0.0])
                continue
            p = np.array(self.obj.matrix_world @ self.obj.pose.bones[bone].head, dtype=np.float64)
            p[2] -= self.floor
            q = self.unturn @ p / self.scale
            q[2] += _SMPL_TOE_HEIGHT
            out.append([float(v) for v in q])
        return out


def _own_channels(obj, names) -> tuple[np.ndarray, np.ndarray]:
    """The armature's pose rotations (w, x, y, z) of `names` and the first one's location, in the
    current frame."""
    q = np.array([tuple(obj.pose.bones[n].rotation_quaternion) for n in names], dtype=np.float64)
    return q, np.array(tuple(obj.pose.bones[names[0]].location), dtype=np.float64)


def fill_request(context, obj, actions, *, seed: int = 0, model_path=None, frame=None, overrides=None) -> dict:
    """What Fill Between Keys generates, read from the scene (main thread): the armature's keyframes
    (a, b) around `frame` (default the playhead), its poses there as world key poses and its own
    channel values there, the clip's length and the scene's rate; for a rig that is not SINC's
    SMPL armature also the rig and its bone map (`overrides`: SMPL joint -> bone, as Retarget's)."""
    import sinc
    from . import armature, keyframes, retarget
    if obj is None or obj.type != 'ARMATURE':
        raise sinc.SincError("fill between keys: select an armature with keyframes")
    actions = [a.strip() for a in actions if a and a.strip()]
    if not actions:
        raise sinc.SincError("fill between keys: add the action(s) the in-between does to the list")
    scene = context.scene
    current = scene.frame_current
    a, b = keys_around(obj, current if frame is None else frame)
    rate = keyframes.scene_rate(scene)
    request = dict(actions=actions, a=a, b=b, rate=rate, seed=seed, model_path=model_path, seconds=(b - a) / rate,
                   rig=None, overrides=dict(overrides or {}))
    if armature.is_smpl_armature(obj):
        pose, names = (lambda: _smpl_joints(obj)), list(sinc.JOINT_NAMES)
    else:
        rig = retarget.rig_of(obj)
        probe = sinc.retarget_to_rig(sinc.Motion.rest(2), rig, request["overrides"], quality=False)
        names = retarget.keyed_bones(rig, probe)[1]
        euler = [n for n in names if obj.pose.bones[n].rotation_mode != 'QUATERNION']
        if euler:
            raise sinc.SincError(f"fill between keys: bone '{euler[0]}' of '{obj.name}' rotates in "
                                 f"{obj.pose.bones[euler[0]].rotation_mode} Euler; the in-between is keyed as "
                                 f"quaternions (set its rotation mode to Quaternion)")
        pose = _RigPose(obj, rig, probe).joints
        request["rig"] = rig
    request["names"] = names
    keys, own = [], []
    try:
        for f in (a, b):
            scene.frame_set(f)
            keys.append({"time": (f - a) / rate, "joints": pose(), "world": True})
            own.append(_own_channels(obj, names))
    finally:
        scene.frame_set(current)
    request["keys"], request["own"] = keys, own
    return request


def fill_channels(request: dict) -> tuple[np.ndarray, np.ndarray]:
    """The in-between of a fill_request (no scene access: runs in a worker thread): the actions
    generated with both poses as world keys, at the scene's rate, as the keyed bones' (b - a + 1,
    B, 4) rotations and the first bone's (b - a + 1, 3) locations."""
    import sinc
    from . import keyframes, retarget
    model = sinc.load_model(request["model_path"] or None)
    seconds = request["seconds"] + 1.0 / model.fps  # the last key on the clip's last frame
    motion = sinc.generate(request["actions"], seconds=seconds, seed=request["seed"], model=model,
                           keys=request["keys"])[0]
    motion = keyframes.at_rate(motion, request["rate"])
    if request["rig"] is None:
        return sinc.armature_channels(motion)
    result = sinc.retarget_to_rig(motion, request["rig"], request["overrides"], quality=False)
    mapped = retarget.keyed_bones(request["rig"], result)[0]
    return result["quaternions"][:, mapped], result["root_location"]


def _qmul(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    pw, px, py, pz = np.moveaxis(p, -1, 0)
    qw, qx, qy, qz = np.moveaxis(q, -1, 0)
    return np.stack([pw * qw - px * qx - py * qy - pz * qz, pw * qx + px * qw + py * qz - pz * qy,
                     pw * qy - px * qz + py * qw + pz * qx, pw * qz + px * qy - py * qx + pz * qw], axis=-1)


def _onto_keys(request: dict, quaternions: np.ndarray, root_location: np.ndarray):
    """The channels with the offsets from the armature's own values at both keys blended in
    linearly (each bone's rotation offset, the root's location offset): frame a and frame b are
    then the armature's own poses, whatever the retarget or the key fit left between them."""
    n = min(request["b"] - request["a"] + 1, quaternions.shape[0])
    q = np.asarray(quaternions[:n], np.float64)
    loc = np.asarray(root_location[:n], np.float64)
    conj = np.array([1.0, -1.0, -1.0, -1.0])
    (own_qa, own_la), (own_qb, own_lb) = request["own"]
    off_a = _qmul(own_qa, q[0] * conj)
    off_b = _qmul(own_qb, q[n - 1] * conj)
    off_b[(off_a * off_b).sum(-1) < 0] *= -1
    s = np.linspace(0.0, 1.0, n)[:, None, None]
    off = (1 - s) * off_a + s * off_b
    off /= np.linalg.norm(off, axis=-1, keepdims=True)
    t = s[:, :, 0]
    return _qmul(off, q), loc + (1 - t) * (own_la - loc[0]) + t * (own_lb - loc[n - 1])


def write_fill(obj, request: dict, channels) -> int:
    """Keys the in-between on every frame strictly between the two keys. Returns the frames written."""
    from . import keyframes
    quaternions, root_location = _onto_keys(request, *channels)
    keyframes.key_frames_between(obj, quaternions, root_location, request["names"], request["a"], request["b"])
    return request["b"] - request["a"] - 1


def fill_between_keys(context, obj, actions, *, seed: int = 0, model_path=None, frame=None, overrides=None) -> int:
    """Fills an armature's motion between two of its keyframes (around `frame`, default the
    playhead) with the actions, keyed on every frame strictly between them (keys there are
    replaced; the two keys stay). Returns the frames written."""
    request = fill_request(context, obj, actions, seed=seed, model_path=model_path, frame=frame, overrides=overrides)
    return write_fill(obj, request, fill_channels(request))
