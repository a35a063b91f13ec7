"""Which actions can the model make? Kinematic signatures and an action recogniser.

Two independent judges of a motion, both checked on real clips first:

* a **kinematic signature** per action family: a single measured figure and a threshold that
  real clips of the family pass ("feet off the floor" for hops and jumps, "ankle height" for
  kicks, "pelvis near the floor at the end" for lying down, ...);
* an **action recogniser** trained on the real train clips (the ACTOR / Action2Motion protocol:
  its accuracy on real test clips is the ceiling for generated motion). Here it is a
  multinomial logistic regression over time-pooled joint features (positions relative to the
  pelvis in the clip's starting frame, pelvis height, ground velocity, joint speeds; mean, spread,
  extremes and four time segments), small enough to train in seconds with numpy.

``scripts/coverage.py`` runs both over every content of the dataset: real test clips, their
reconstructions through the autoencoder, and motions generated from each content's own texts.
"""
from __future__ import annotations

import collections
from dataclasses import dataclass

import numpy as np

from ._native import canonicalize, forward_kinematics

# SMPL-22 joint indices used here
PELVIS, L_KNEE, R_KNEE, HEAD = 0, 4, 5, 15
L_ANKLE, R_ANKLE, L_FOOT, R_FOOT = 7, 8, 10, 11
L_SHOULDER, R_SHOULDER, L_ELBOW, R_ELBOW, L_WRIST, R_WRIST = 16, 17, 18, 19, 20, 21


@dataclass(frozen=True)
class Signature:
    """One family's figure (``measure(positions, fps)`` -> float) and its pass threshold."""
    family: str
    what: str            # the figure, in words, with its unit
    measure: object
    threshold: float
    above: bool = True   # pass when the figure is above the threshold (else below)

    def passes(self, value: float) -> bool:
        return bool(value > self.threshold) if self.above else bool(value < self.threshold)


def _floor(p: np.ndarray) -> float:
    """The clip's floor height: a low percentile of the lower foot over time (robust to a
    foot that dips through the floor for a frame)."""
    lower = np.minimum(p[:, [L_ANKLE, L_FOOT], 2].min(axis=1), p[:, [R_ANKLE, R_FOOT], 2].min(axis=1))
    return float(np.percentile(lower, 5))


def _smooth_speed(p: np.ndarray, fps: float) -> np.ndarray:
    """(T-1, J) joint speeds in m/s over a 3-frame moving average of the positions."""
    if len(p) >= 3:
        p = (p[:-2] + p[1:-1] + p[2:]) / 3.0
    return np.linalg.norm(np.diff(p, axis=0), axis=-1) * fps


def airborne_height(p, fps):
    """The lower foot's highest point above the floor (m): both feet leave the ground."""
    lower = np.minimum(p[:, [L_ANKLE, L_FOOT], 2].min(axis=1), p[:, [R_ANKLE, R_FOOT], 2].min(axis=1))
    return float(lower.max() - _floor(p))


def foot_peak(p, fps):
    """The highest ankle above the floor (m)."""
    return float(p[:, [L_ANKLE, R_ANKLE], 2].max() - _floor(p))


def pelvis_end_height(p, fps):
    """The pelvis above the floor over the last fifth of the clip (median, m)."""
    tail = p[-max(1, len(p) // 5):, PELVIS, 2]
    return float(np.median(tail) - _floor(p))


def pelvis_drop(p, fps):
    """How far the pelvis sinks below its starting height (m)."""
    return float(p[:3, PELVIS, 2].mean() - p[:, PELVIS, 2].min())


def pelvis_median_height(p, fps):
    """The pelvis above the floor, median over the clip (m): seated, crouched, kneeling, crawling."""
    return float(np.median(p[:, PELVIS, 2]) - _floor(p))


def seated_end(p, fps):
    """1 when the pelvis ends 0.3-0.75 m above the floor after sinking > 0.2 m (seated), else 0."""
    end = pelvis_end_height(p, fps)
    return float(0.3 < end < 0.75 and pelvis_drop(p, fps) > 0.2)


def pelvis_rise(p, fps):
    """How far the pelvis rises from its start to the end of the clip (m): getting up."""
    tail = p[-max(1, len(p) // 5):, PELVIS, 2]
    return float(np.median(tail) - p[:3, PELVIS, 2].mean())


def hand_floor_gap(p, fps):
    """The lowest either wrist gets above the floor (m): a hand reaches the floor, whether the
    body squats or bends at the waist to get it there."""
    return float(p[:, [L_WRIST, R_WRIST], 2].min() - _floor(p))


def head_below_pelvis(p, fps):
    """The deepest the head gets below the pelvis (m; > 0 when upside down at some frame)."""
    return float((p[:, PELVIS, 2] - p[:, HEAD, 2]).max())


# Per-frame curves of three figures below (scripts/signature-over-time.py shows where in a clip
# a reconstruction loses them); each figure is its curve's reduction.
def wrist_speed_curve(p, fps):
    """(T-1,) the faster wrist's speed per frame (m/s, 3-frame smoothed)."""
    return _smooth_speed(p[:, [L_WRIST, R_WRIST]], fps).max(axis=1)


def head_drop_curve(p, fps):
    """(T,) how far the head is below its starting height relative to the pelvis, per frame (m)."""
    rel = p[:, HEAD, 2] - p[:, PELVIS, 2]
    return rel[:3].mean() - rel


def limb_speed_curve(p, fps):
    """(T-1,) mean speed of wrists and ankles per frame (m/s, 3-frame smoothed)."""
    return _smooth_speed(p[:, [L_WRIST, R_WRIST, L_ANKLE, R_ANKLE]], fps).mean(axis=1)


def wrist_peak_speed(p, fps):
    """The fastest wrist (m/s, 3-frame smoothed)."""
    return float(wrist_speed_curve(p, fps).max()) if len(p) > 1 else 0.0


def head_drop(p, fps):
    """How far the head sinks relative to the pelvis (m): the upper body bends forward."""
    return float(head_drop_curve(p, fps).max())


def limb_speed(p, fps):
    """Mean speed of wrists and ankles (m/s)."""
    return float(limb_speed_curve(p, fps).mean()) if len(p) > 1 else 0.0


def turn_degrees(p, fps):
    """Total turn of the hip line about the vertical (degrees, unwrapped, absolute)."""
    across = p[:, 1, :2] - p[:, 2, :2]  # left hip - right hip
    heading = np.unwrap(np.arctan2(across[:, 1], across[:, 0]))
    return float(abs(np.degrees(heading[-1] - heading[0])))


def turn_rate(p, fps):
    """Mean turn of the hip line (degrees per second): real clips are 1-10 s long."""
    return turn_degrees(p, fps) / max(1e-9, (len(p) - 1) / fps)


def pelvis_path(p, fps):
    """Length of the pelvis' ground path (m), 3-frame smoothed."""
    g = p[:, PELVIS, :2]
    if len(g) >= 3:
        g = (g[:-2] + g[1:-1] + g[2:]) / 3.0
    return float(np.linalg.norm(np.diff(g, axis=0), axis=1).sum())


def pelvis_travel(p, fps):
    """Straight-line distance the pelvis travels over the ground (m)."""
    return float(np.linalg.norm(p[-1, PELVIS, :2] - p[0, PELVIS, :2]))


def travel_speed(p, fps):
    """Straight-line ground travel of the pelvis per second (m/s)."""
    return pelvis_travel(p, fps) / max(1e-9, (len(p) - 1) / fps)


def _hand_up_share(p, wrist, shoulder):
    return float(np.mean(p[:, wrist, 2] - p[:, shoulder, 2] > 0.05))


def right_hand_up(p, fps):
    """Share of frames with the right wrist above the right shoulder."""
    return _hand_up_share(p, R_WRIST, R_SHOULDER)


def left_hand_up(p, fps):
    """Share of frames with the left wrist above the left shoulder."""
    return _hand_up_share(p, L_WRIST, L_SHOULDER)


def both_hands_up(p, fps):
    """Share of frames with both wrists above their shoulders."""
    return float(np.mean((p[:, R_WRIST, 2] - p[:, R_SHOULDER, 2] > 0.05) & (p[:, L_WRIST, 2] - p[:, L_SHOULDER, 2] > 0.05)))


def elbow_knee_gap(p, fps):
    """The closest an elbow comes to the opposite knee (m)."""
    d1 = np.linalg.norm(p[:, L_ELBOW] - p[:, R_KNEE], axis=1).min()
    d2 = np.linalg.norm(p[:, R_ELBOW] - p[:, L_KNEE], axis=1).min()
    return float(min(d1, d2))


SIGNATURES = {s.family: s for s in [
    Signature("airborne", "lower foot's highest point above the floor, m", airborne_height, 0.10),
    Signature("kick", "highest ankle above the floor, m", foot_peak, 0.40),
    Signature("lie", "pelvis above the floor over the last fifth, m", pelvis_end_height, 0.40, above=False),
    Signature("low", "pelvis drop below its start, m", pelvis_drop, 0.15),
    Signature("floor_reach", "lowest wrist above the floor, m", hand_floor_gap, 0.35, above=False),
    Signature("fast_wrist", "fastest wrist, m/s", wrist_peak_speed, 2.0),
    Signature("bow", "head drop relative to the pelvis, m", head_drop, 0.12),
    Signature("dance", "mean wrist and ankle speed, m/s", limb_speed, 0.4),
    Signature("turn", "turn of the hips, degrees per second", turn_rate, 25.0),
    Signature("still", "pelvis ground path, m", pelvis_path, 0.4, above=False),
    Signature("travel", "pelvis ground travel per second, m/s", travel_speed, 0.3),
    Signature("right_hand_up", "share of frames right wrist above shoulder", right_hand_up, 0.15),
    Signature("left_hand_up", "share of frames left wrist above shoulder", left_hand_up, 0.15),
    Signature("both_hands_up", "share of frames both wrists above shoulders", both_hands_up, 0.15),
    Signature("elbow_knee", "closest elbow to the opposite knee, m", elbow_knee_gap, 0.25, above=False),
    Signature("low_pelvis", "pelvis above the floor, median, m", pelvis_median_height, 0.7, above=False),
    Signature("seated", "ends seated (1) or not (0)", seated_end, 0.5),
    Signature("rise", "pelvis rise from start to end, m", pelvis_rise, 0.3),
    Signature("inverted", "head below the pelvis at its deepest, m", head_below_pelvis, 0.0),
]}

# Content label -> its family (contents not listed have no signature).
FAMILY = {
    "hopBothLegs1hops": "airborne", "hop": "airborne", "jump": "airborne", "jump-across": "airborne",
    "kickLFront1Reps": "kick", "kick": "kick",
    "lieDownFloor": "lie",
    "squat1Reps": "low",
    # HDM05's actors put the object down squatting (pelvis 0.3-0.6 m lower) or bent at the waist
    # (0.05-0.1 m): the hand at the floor is what all 30 real clips share (wrist 0.28 m or lower;
    # squats 0.32 m or higher; walks, waves, throws, kicks, HDM05's hops, bows 0.5 m or higher).
    "depositFloorR": "floor_reach",
    "throwBasketball": "fast_wrist", "punch": "fast_wrist", "box": "fast_wrist", "slash": "fast_wrist",
    "bow": "bow",
    "dance-long": "dance", "dance-short": "dance", "dance": "dance",
    "jogLeftCircle4StepsRstart": "turn",
    "idle": "still",
    "walk": "travel", "run": "travel", "dash": "travel", "walk-back": "travel", "walk-left": "travel",
    "walk-right": "travel", "sneak2StepsLStart": "travel", "walk-turn-left": "travel", "walk-turn-right": "travel",
    "wave-right-hand": "right_hand_up", "raise-up-right-hand": "right_hand_up", "grabHighR": "right_hand_up",
    "wave-left-hand": "left_hand_up", "raise-up-left-hand": "left_hand_up", "respond": "left_hand_up",
    "wave-both-hands": "both_hands_up", "raise-up-both-hands": "both_hands_up", "byebye": "both_hands_up",
    "rotateArmsBothBackward1Reps": "both_hands_up",
    "elbowToKnee1RepsLelbowStart": "elbow_knee",
    # DeepMimic and Quaternius
    "sit-down": "seated", "sit": "low_pelvis", "drive": "low_pelvis", "kneel": "low_pelvis", "crouch": "low_pelvis",
    "crawl": "low_pelvis", "fall-down": "lie", "get-up": "rise", "stand-up": "rise",
    "cartwheel": "inverted", "backflip": "inverted", "sideflip": "inverted", "roll": "inverted",
    "spin": "turn", "zombie-walk": "travel",
}


def first_seconds(motion, fps: float, seconds: float):
    """The motion at ``fps`` (resampled when its own rate differs), cut to its first ``seconds``:
    a real clip as the recogniser, the signatures and the autoencoder read it."""
    if abs(motion.fps - fps) > 1e-6:
        motion = motion.resample(fps)
    return motion.slice(0, min(motion.frames, int(round(seconds * fps))))


def positions(motion) -> np.ndarray:
    """(T, 22, 3) joint positions in metres of the canonicalised motion (start at the origin,
    facing +Y, Z up)."""
    return np.asarray(forward_kinematics(canonicalize(motion)), dtype=np.float64)


def signature(motion, content: str):
    """(family, figure, passes) of the content's family for this motion, or None when the
    content has no signature."""
    family = FAMILY.get(content)
    if family is None:
        return None
    s = SIGNATURES[family]
    value = s.measure(positions(motion), motion.fps)
    return family, value, s.passes(value)


def content_text(clips, readable=lambda text: True):
    """The content's plain sentence: the most common first text of its clips without a style
    adverb (Bandai's styled clips carry 'walk forward happily' first and 'walk forward' second),
    among those whose every word the model knows when there are any: CMU's ballet takes are
    described in words no vocabulary has ('dance, attitude or arabesque, jete en tourant and bend
    backwards'), and a text the model cannot read tests its vocabulary, not the content."""
    plain = [c["texts"][0] for c in clips if c["style"] in ("", "normal")]
    if plain:
        known = [t for t in plain if readable(t)]
        return collections.Counter(known or plain).most_common(1)[0][0]
    return clips[0]["texts"][1 if len(clips[0]["texts"]) > 1 and clips[0]["style"] else 0]


def same_text_groups(texts: dict) -> dict:
    """Contents generated from one sentence are one action to the recogniser's judgement: each
    content maps to the sorted contents that share its plain sentence (itself included). Bandai's
    'dance-short' and the other datasets' 'dance' are both asked for as "dance"; a model given the
    same words cannot be asked which dataset's dance it should make."""
    by_text = collections.defaultdict(list)
    for content, text in texts.items():
        by_text[text.strip().lower()].append(content)
    return {content: tuple(sorted(by_text[text.strip().lower()])) for content, text in texts.items()}


def generation_seconds(real_seconds, longest: float, shortest: float = 1.0) -> float:
    """How long a content's generated samples are: the median length of its real clips (what the
    recogniser learned it from; HDM05's arm rotations last 0.8 s, and 5 s of them reads as raising
    the arms), kept within [shortest, longest] seconds, to 0.01 s."""
    if len(real_seconds) == 0:
        raise ValueError("generation_seconds: no real clips to take a length from")
    median = float(np.median(np.asarray(real_seconds, dtype=np.float64)))
    return round(min(max(median, shortest), longest), 2)


# ---------------------------------------------------------------- the recogniser

def clip_features(motion) -> np.ndarray:
    """One vector per clip: per-frame pelvis-relative joints (66), pelvis height (1), ground
    velocity (2) and joint speeds (22), pooled over time as mean, std, min, max and the means of
    four consecutive segments."""
    p = positions(motion)
    T = len(p)
    rel = (p - p[:, :1]).reshape(T, -1)
    height = p[:, PELVIS, 2:3] - _floor(p)
    vel = np.zeros((T, 2))
    vel[1:] = np.diff(p[:, PELVIS, :2], axis=0) * motion.fps
    speed = np.zeros((T, 22))
    speed[1:] = np.linalg.norm(np.diff(p, axis=0), axis=-1) * motion.fps
    frame = np.concatenate([rel, height, vel, speed], axis=1)
    segments = np.array_split(frame, 4) if T >= 4 else [frame] * 4
    pooled = [frame.mean(0), frame.std(0), frame.min(0), frame.max(0)] + [s.mean(0) for s in segments]
    return np.concatenate(pooled).astype(np.float64)


class Recognizer:
    """Multinomial logistic regression (L2, class-balanced) over ``clip_features``."""

    def __init__(self, classes: list[str], mean: np.ndarray, std: np.ndarray, weights: np.ndarray):
        self.classes, self.mean, self.std, self.weights = classes, mean, std, weights

    @staticmethod
    def fit(features: np.ndarray, labels: list[str], l2: float = 1e-3, steps: int = 600,
            learning_rate: float = 0.5, seed: int = 0) -> "Recognizer":
        classes = sorted(set(labels))
        index = {c: i for i, c in enumerate(classes)}
        y = np.array([index[c] for c in labels])
        mean, std = features.mean(0), features.std(0) + 1e-6
        x = np.concatenate([(features - mean) / std, np.ones((len(features), 1))], axis=1)
        counts = np.bincount(y, minlength=len(classes)).astype(np.float64)
        sample_weight = (1.0 / counts[y]) / len(classes)  # every class weighs the same in total
        onehot = np.eye(len(classes))[y]
        rng = np.random.default_rng(seed)
        w = rng.normal(0, 1e-3, (x.shape[1], len(classes)))
        m = np.zeros_like(w)
        v = np.zeros_like(w)
        for step in range(1, steps + 1):  # Adam on the full batch
            logits = x @ w
            logits -= logits.max(1, keepdims=True)
            prob = np.exp(logits)
            prob /= prob.sum(1, keepdims=True)
            grad = x.T @ ((prob - onehot) * sample_weight[:, None]) + l2 * w
            m = 0.9 * m + 0.1 * grad
            v = 0.999 * v + 0.001 * grad * grad
            w -= learning_rate * 0.01 * (m / (1 - 0.9 ** step)) / (np.sqrt(v / (1 - 0.999 ** step)) + 1e-8)
        return Recognizer(classes, mean, std, w)

    def predict(self, features: np.ndarray) -> list[str]:
        x = np.concatenate([(features - self.mean) / self.std, np.ones((len(features), 1))], axis=1)
        return [self.classes[i] for i in np.argmax(x @ self.weights, axis=1)]
