#!/usr/bin/env python3
"""How well a SINC motion lands on a skinned character of other proportions than SMPL (the
shipped mannequin by default): the gait prompts (scripts/gait.py) and the everyday prompts
(sinc.everyday), each generated and retargeted (sinc.pose_character), with per prompt:
- bone directions: mean / max angle (deg) between each SMPL bone and its rig bone, every frame,
  over the arms and legs and over all bones (the torso keeps the rig's own carriage);
- feet: the rig's lowest foot head per frame above its rest floor against the SMPL motion's
  (scaled by the rig's leg length): mean difference and the largest gap (m); the lowest skinned
  sole vertex over the clip (m, the floor is 0);
- stance slip (sinc.gait_figures) of the rig's mapped bone heads against the SMPL motion's own,
  both with the hip centre standing in for the pelvis joint (a ratio over the frames the pelvis
  moves faster than 0.3 m/s: their count is given; with few, and both feet level, which ankle is
  "lower" flips on a millimetre); and by contact: the foot joints' horizontal speed (m/s, the
  rig's divided by the leg scale) on the frames SMPL's contact labels call them planted;
- hands: the rig's wrist relative to its pelvis (divided by the leg scale) against SMPL's, mean
  and max distance (cm).

    PYTHONPATH=python /usr/bin/python3 scripts/retarget-character.py [--character F] [--samples 1] [--json OUT]
"""
import argparse
import json
import sys
import warnings

import numpy as np

import sinc
from sinc import everyday

GAIT_PROMPTS = [["walk forward"], ["walk in a circle"], ["walk backwards"], ["run forward"], ["jog forward"],
                ["stroll"], ["walk forward", "wave with the right hand"], ["walk forward", "raise both hands"],
                ["run forward", "wave with the right hand"]]
FEET = [7, 8, 10, 11]     # SMPL ankles and feet
WRISTS = [20, 21]


def figures(motion, character, rest_heads):
    p = sinc.pose_character(motion, character, vertices=True)
    names = p["names"]
    index = {n: i for i, n in enumerate(names)}
    joint_bone = [index[p["bones"][n]] for n in sinc.JOINT_NAMES[:22]]
    heads = p["heads"]                                  # (T, B, 3)
    rig = heads[:, joint_bone]                          # (T, 22, 3) in SMPL order
    smpl = p["smpl_joints"]
    scale = p["scale"]
    floor = rest_heads[[joint_bone[j] for j in FEET], 2].min()
    rig_low = rig[:, FEET, 2].min(1) - floor
    smpl_low = scale * smpl[:, FEET, 2].min(1)
    # Facing F turns the SMPL motion; compare hand offsets in the rig's own turned frame.
    a = np.radians(p["facing_deg"])
    turn = np.array([[np.cos(a), -np.sin(a), 0.0], [np.sin(a), np.cos(a), 0.0], [0.0, 0.0, 1.0]])
    hand_rig = (rig[:, WRISTS] - rig[:, :1]) / scale
    hand_smpl = (smpl[:, WRISTS] - smpl[:, :1]) @ turn.T
    hand_error = np.linalg.norm(hand_rig - hand_smpl, axis=-1) * 100
    # Stance slip against each skeleton's hip centre (its "pelvis" for the ratio): the
    # mannequin's pelvis bone head sits 5 cm behind its hips, SMPL's 8 cm above them, and a
    # lying or tilting body moves those points differently while the feet do the same.
    rig_c, smpl_c = rig.copy(), smpl.copy()
    rig_c[:, 0], smpl_c[:, 0] = rig[:, 1:3].mean(axis=1), smpl[:, 1:3].mean(axis=1)
    slip_rig = sinc.gait_figures(rig_c, motion.fps)["stance_slip"]
    slip_smpl = sinc.gait_figures(smpl_c, motion.fps)["stance_slip"]
    # Planted feet, by contact: each foot joint's horizontal speed (m/s, the rig's divided by the
    # leg scale) over the frames SMPL's own contact labels call it planted.
    contacts = sinc.foot_contact_labels(motion) > 0.5                     # (T, 4) for FEET
    planted = contacts[1:] & contacts[:-1]
    speed = lambda J, k: np.linalg.norm(np.diff(J[:, FEET[k], :2], axis=0), axis=1) * motion.fps
    rig_planted = np.concatenate([speed(rig, k)[planted[:, k]] / scale for k in range(4)])
    smpl_planted = np.concatenate([speed(smpl, k)[planted[:, k]] for k in range(4)])
    return {
        "planted_rig_m_s": float(rig_planted.mean()) if rig_planted.size else float("nan"),
        "planted_smpl_m_s": float(smpl_planted.mean()) if smpl_planted.size else float("nan"),
        "moving_frames": int(sinc.gait_figures(smpl_c, motion.fps)["moving_frames"]),
        "mean_angle_deg": p["quality"]["mean_angle_deg"], "max_angle_deg": p["quality"]["max_angle_deg"],
        "limb_mean_angle_deg": p["quality"]["limb_mean_angle_deg"], "limb_max_angle_deg": p["quality"]["limb_max_angle_deg"],
        "foot_gap_mean_m": float(np.mean(rig_low - smpl_low)), "foot_gap_max_m": float(np.max(np.abs(rig_low - smpl_low))),
        "lowest_vertex_m": float(p["vertices"][..., 2].min()),
        "slip_rig": float(slip_rig), "slip_smpl": float(slip_smpl),
        "hand_error_mean_cm": float(hand_error.mean()), "hand_error_max_cm": float(hand_error.max()),
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--character", default=None, help="a .sincchar file (default: the shipped mannequin)")
    ap.add_argument("--model", default=None)
    ap.add_argument("--samples", type=int, default=1)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--json", default=None, help="also write the rows here")
    args = ap.parse_args()
    sinc._native.set_num_threads(1)
    model = sinc.load_model(args.model)
    rest_heads = sinc.load_character(args.character)["heads"]  # the rig at rest: its floor
    prompts = GAIT_PROMPTS + [actions for actions, _ in everyday.PROMPTS if actions not in GAIT_PROMPTS]
    rows = []
    print("| prompt | limb angle ° mean / max | all bones ° mean / max | lowest foot vs SMPL m: mean / max gap | lowest sole vertex m "
          "| stance slip rig / SMPL (moving frames) | planted-foot speed m/s rig / SMPL | wrist vs SMPL cm: mean / max |")
    print("|---|---|---|---|---|---|---|---|")
    for actions in prompts:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            motions = sinc.generate(actions, seconds=5.0, samples=args.samples, seed=args.seed, model=model)
        per = [figures(m, args.character, rest_heads) for m in motions]
        row = {k: float(np.nanmean([r[k] for r in per])) for k in per[0]}
        row["max_angle_deg"] = max(r["max_angle_deg"] for r in per)
        row["limb_max_angle_deg"] = max(r["limb_max_angle_deg"] for r in per)
        row["foot_gap_max_m"] = max(r["foot_gap_max_m"] for r in per)
        row["lowest_vertex_m"] = min(r["lowest_vertex_m"] for r in per)
        row["hand_error_max_cm"] = max(r["hand_error_max_cm"] for r in per)
        row["prompt"] = " + ".join(actions)
        rows.append(row)
        print(f"| {row['prompt']} | {row['limb_mean_angle_deg']:.2f} / {row['limb_max_angle_deg']:.2f} "
              f"| {row['mean_angle_deg']:.2f} / {row['max_angle_deg']:.2f} "
              f"| {row['foot_gap_mean_m']:+.3f} / {row['foot_gap_max_m']:.3f} | {row['lowest_vertex_m']:+.3f} "
              f"| {row['slip_rig']:.3f} / {row['slip_smpl']:.3f} ({row['moving_frames']:.0f}) "
              f"| {row['planted_rig_m_s']:.3f} / {row['planted_smpl_m_s']:.3f} "
              f"| {row['hand_error_mean_cm']:.1f} / {row['hand_error_max_cm']:.1f} |", flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
