// Motion-quality metrics on 22 world joint positions (DESIGN §5), no LibTorch.
//
// Usage:
//   sinc::JointTrack gen = sinc::joint_track_from_motion(generated);
//   sinc::JointTrack ref = sinc::joint_track_from_motion(ground_truth);
//   sinc::PositionalErrors e = sinc::positional_errors(gen, ref);   // APE / AVE, aligned
//   sinc::AnimatorMetrics a = sinc::animator_metrics(gen);          // skating, penetration, jitter
//
// Positional errors follow the TEMOS evaluation code (Petrovich et al. 2022), in our Z-up world:
//  - alignment of each sequence on its own: floor (lowest foot joint over the whole sequence)
//    at z = 0, the frame-0 body heading (from hips and shoulders) along +Y, the frame-0 root
//    position over the origin;
//  - "root" = the pelvis (x, y, z); "trajectory" = the pelvis (x, y); "global" = all 22 joints;
//    "local" = the 21 non-root joints relative to the pelvis in the ground plane, rotated into
//    the frame's own body heading, with their height above the floor kept (TEMOS' rifke
//    "poses_local");
//  - APE: mean over frames of the L2 distance (then the mean over joints);
//  - AVE: per joint, the variance over time of each coordinate (divisor T - 1); the L2 norm of
//    the difference of the two variance vectors; then the mean over joints;
//  - sequences are compared on their first min(len) frames; over a set, APE is weighted by
//    frames and AVE by sequences (as TEMOS).
// Animator metrics use the raw world positions (the floor is the world's z = 0, which is
// where our data pipeline puts it and what the model learned), not the aligned ones.
#pragma once
#include <vector>

#include "sinc/motion.h"

namespace sinc {

// World joint positions: frames x joints, frame-major, Z up, metres.
struct JointTrack {
  double fps = 20.0;
  int frames = 0;
  int joints = 0;
  std::vector<Vec3> xyz;
  const Vec3& at(int t, int j) const { return xyz[static_cast<size_t>(t) * joints + j]; }
  Vec3& at(int t, int j) { return xyz[static_cast<size_t>(t) * joints + j]; }
};

// Forward kinematics of the 22 body joints.
JointTrack joint_track_from_motion(const Motion& m);
// Throws sinc::Error naming `what` when sizes disagree, fps <= 0, fewer than 22 joints or a
// value is not finite.
void joint_track_validate(const JointTrack& t, const char* what);
// First n frames.
JointTrack joint_track_head(const JointTrack& t, int frames);

// Body heading at frame t: angle (radians, atan2(y, x)) of the ground-plane facing direction,
// up x (right - left) over hips and shoulders.
double joint_track_heading(const JointTrack& t, int frame);
// Lowest foot-joint (ankles and feet) height over all frames.
double joint_track_floor(const JointTrack& t);
// DESIGN §5 alignment: floor at 0, frame-0 heading along +Y, frame-0 root over the origin.
JointTrack joint_track_align(const JointTrack& t);

// APE / AVE of one generated sequence against its reference, metres.
struct PositionalErrors {
  double ape_root = 0, ape_traj = 0, ape_local = 0, ape_global = 0;
  double ave_root = 0, ave_traj = 0, ave_local = 0, ave_global = 0;
  // "local" restricted to the given part joints (pairs: the joints of the second action B):
  // does the motion do B's movement? Not part of TEMOS; 0 with part_sequences 0 when unused.
  double ape_part = 0, ave_part = 0;
  int frames = 0;          // frames compared (weights APE in a set mean)
  int sequences = 0;       // 1 for one pair; the count in a set mean
  int part_frames = 0, part_sequences = 0;  // the same for ape_part / ave_part
};
// Aligns both, compares the first min(len) frames (at least 2: AVE needs a variance).
// Both tracks must have the same fps and joint count. `part_joints` (body joints 1..21, may
// be empty) selects the joints of ape_part / ave_part.
PositionalErrors positional_errors(const JointTrack& generated, const JointTrack& reference,
                                   const std::vector<int>& part_joints = {});
// Set mean: APE weighted by frames, AVE by sequences. Empty input -> all zero.
PositionalErrors positional_errors_mean(const std::vector<PositionalErrors>& per_sequence);

// Thresholds of the animator metrics. Defaults were chosen on the real motions of our data set
// (docs/RESULTS.md, "Animator metrics"): a joint is in ground contact while it is below its
// contact height AND its vertical speed is small (a foot passing low through a swing is not a
// contact).
struct AnimatorParams {
  double ankle_contact_height = 0.10;   // m above z = 0 (SMPL ankle joint centre; a standing
                                        //   real ankle sits at 0.08-0.11 m, median 0.093)
  double foot_contact_height = 0.05;    // m above z = 0 (SMPL foot joint at the toe base; a
                                        //   standing real one at 0.00-0.024 m)
  double contact_vertical_speed = 0.10; // m/s, |dz/dt| below this while in contact
  double skate_speed = 0.20;            // m/s horizontal: a contact sample faster than this skates
};
AnimatorParams animator_params_default();

struct AnimatorMetrics {
  // Foot joints: left/right ankle and left/right foot (SMPL 7, 8, 10, 11).
  double foot_skate_speed = 0;     // mean horizontal speed (m/s) of foot joints during contact
  double foot_skate_ratio = 0;     // fraction of contact samples faster than skate_speed
  double foot_contact_ratio = 0;   // fraction of foot samples in contact (context for the above)
  double penetration_mean = 0;     // mean depth (m) below z = 0 over all foot samples (0 above)
  double penetration_max = 0;      // deepest foot-joint depth (m) below z = 0
  double penetration_ratio = 0;    // fraction of frames with some foot joint below z = 0
  double jitter = 0;               // mean jerk magnitude (m/s^3) over all joints and frames
  // Sample counts (weights of a set mean).
  long contact_samples = 0, foot_step_samples = 0, foot_samples = 0, frames = 0, jerk_samples = 0;
};
// Speeds are forward differences between consecutive frames; jerk is the third finite
// difference times fps^3 (needs 4 frames, else jitter 0 with jerk_samples 0).
AnimatorMetrics animator_metrics(const JointTrack& t, const AnimatorParams& p = animator_params_default());
// Set mean weighted by the sample counts; penetration_max is the maximum.
AnimatorMetrics animator_metrics_mean(const std::vector<AnimatorMetrics>& per_sequence);

// Cosine similarity of two equally long vectors (0 when either is zero).
double cosine_similarity(const float* a, const float* b, int n);
// TEMOS score of one pair of motion-encoder means: (1 + cos) / 2, in [0, 1].
double temos_score(const float* generated_mu, const float* reference_mu, int n);

// Motion-to-text retrieval over a set. similarity[i][k]: motion i against candidate text k;
// candidate 0 is the positive. Rank = 1 + number of negatives scoring at least as high as the
// positive (ties count against it, so a constant encoder cannot look good).
struct RetrievalScores {
  double r1 = 0, r2 = 0, r3 = 0, r5 = 0, r10 = 0;  // fractions in [0, 1]
  double median_rank = 0;
  int queries = 0;
  int candidates = 0;                               // per query (32 in the paper's protocol)
};
RetrievalScores retrieval_scores(const std::vector<std::vector<double>>& similarity);

}  // namespace sinc
