// Positional errors (APE/AVE, TEMOS protocol), animator metrics, TEMOS score and retrieval
// ranks. See metrics.h for the definitions.
#include "sinc/metrics.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "sinc/error.h"
#include "sinc/kinematics.h"
#include "sinc/skeleton.h"

namespace sinc {
namespace {

constexpr int kFootJoints[] = {SMPL_LEFT_ANKLE, SMPL_RIGHT_ANKLE, SMPL_LEFT_FOOT, SMPL_RIGHT_FOOT};

bool is_ankle(int j) { return j == SMPL_LEFT_ANKLE || j == SMPL_RIGHT_ANKLE; }

// Rotation about +Z by angle a applied to (x, y).
Vec3 rotate_z(const Vec3& v, double c, double s) { return Vec3(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()); }

// Variance over frames of each coordinate of a sequence of vectors (divisor T - 1).
template <typename Get>
Vec3 variance(int frames, Get get) {
  Vec3 mean = Vec3::Zero();
  for (int t = 0; t < frames; ++t) mean += get(t);
  mean /= frames;
  Vec3 var = Vec3::Zero();
  for (int t = 0; t < frames; ++t) var += (get(t) - mean).cwiseAbs2();
  return var / (frames - 1);
}

// Root-relative, heading-local joint (TEMOS rifke poses_local) of an aligned track.
struct LocalFrame {
  double c = 1, s = 0;  // rotation undoing the frame's heading
};

}  // namespace

JointTrack joint_track_from_motion(const Motion& m) {
  m.validate("joint_track_from_motion");
  JointTrack t;
  t.fps = m.fps;
  t.frames = m.frames();
  t.joints = kNumBodyJoints;
  t.xyz = forward_kinematics(m, kNumBodyJoints);
  return t;
}

void joint_track_validate(const JointTrack& t, const char* what) {
  const std::string w(what);
  check(std::isfinite(t.fps) && t.fps > 0, w + ": fps must be positive, got " + std::to_string(t.fps));
  check(t.joints >= kNumBodyJoints, w + ": needs the 22 SMPL body joints, has " + std::to_string(t.joints));
  check(t.frames >= 0 && t.xyz.size() == static_cast<size_t>(t.frames) * t.joints,
        w + ": xyz holds " + std::to_string(t.xyz.size()) + " points, expected frames x joints = " +
            std::to_string(static_cast<long>(t.frames) * t.joints));
  for (size_t i = 0; i < t.xyz.size(); ++i)
    check(t.xyz[i].allFinite(), w + ": non-finite position at frame " + std::to_string(i / t.joints) + ", joint " +
                                    std::to_string(i % t.joints));
}

JointTrack joint_track_head(const JointTrack& t, int frames) {
  check(frames >= 0 && frames <= t.frames, "joint_track_head: frame count out of range");
  JointTrack h = t;
  h.frames = frames;
  h.xyz.resize(static_cast<size_t>(frames) * t.joints);
  return h;
}

double joint_track_heading(const JointTrack& t, int f) {
  check(f >= 0 && f < t.frames, "joint_track_heading: frame out of range");
  // right - left over hips and shoulders, in the ground plane; facing = up x across.
  const Vec3 across = (t.at(f, SMPL_RIGHT_HIP) - t.at(f, SMPL_LEFT_HIP)) +
                      (t.at(f, SMPL_RIGHT_SHOULDER) - t.at(f, SMPL_LEFT_SHOULDER));
  const double fx = -across.y(), fy = across.x();  // (0,0,1) x (ax, ay, .) = (-ay, ax, 0)
  if (fx == 0 && fy == 0) return M_PI / 2;         // degenerate body: call it already +Y
  return std::atan2(fy, fx);
}

double joint_track_floor(const JointTrack& t) {
  check(t.frames > 0, "joint_track_floor: empty track");
  double floor = t.at(0, kFootJoints[0]).z();
  for (int f = 0; f < t.frames; ++f)
    for (int j : kFootJoints) floor = std::min(floor, t.at(f, j).z());
  return floor;
}

JointTrack joint_track_align(const JointTrack& in) {
  joint_track_validate(in, "joint_track_align");
  check(in.frames > 0, "joint_track_align: empty track");
  const double floor = joint_track_floor(in);
  const Vec3 origin(in.at(0, SMPL_PELVIS).x(), in.at(0, SMPL_PELVIS).y(), floor);
  const double turn = M_PI / 2 - joint_track_heading(in, 0);  // frame-0 facing -> +Y
  const double c = std::cos(turn), s = std::sin(turn);
  JointTrack out = in;
  for (auto& p : out.xyz) p = rotate_z(p - origin, c, s);
  return out;
}

PositionalErrors positional_errors(const JointTrack& generated, const JointTrack& reference,
                                   const std::vector<int>& part_joints) {
  joint_track_validate(generated, "positional_errors: generated");
  joint_track_validate(reference, "positional_errors: reference");
  check(generated.joints == reference.joints, "positional_errors: joint counts differ");
  check(std::abs(generated.fps - reference.fps) < 1e-9,
        "positional_errors: fps differ (" + std::to_string(generated.fps) + " vs " + std::to_string(reference.fps) +
            "); resample first");
  const int T = std::min(generated.frames, reference.frames);
  check(T >= 2, "positional_errors: need at least 2 common frames, have " + std::to_string(T));
  const JointTrack g = joint_track_align(joint_track_head(generated, T));
  const JointTrack r = joint_track_align(joint_track_head(reference, T));
  const int J = kNumBodyJoints;

  std::vector<LocalFrame> lg(T), lr(T);
  for (int f = 0; f < T; ++f) {
    const double ag = M_PI / 2 - joint_track_heading(g, f), ar = M_PI / 2 - joint_track_heading(r, f);
    lg[f] = {std::cos(ag), std::sin(ag)};
    lr[f] = {std::cos(ar), std::sin(ar)};
  }
  auto local = [&](const JointTrack& tr, const std::vector<LocalFrame>& lf, int f, int j) {
    Vec3 d = tr.at(f, j) - tr.at(f, SMPL_PELVIS);
    d.z() = tr.at(f, j).z();  // height above the floor kept, as TEMOS
    return rotate_z(d, lf[f].c, lf[f].s);
  };
  auto flat = [](Vec3 v) { v.z() = 0; return v; };

  PositionalErrors e;
  e.frames = T;
  e.sequences = 1;
  double ape_global = 0, ape_local = 0;
  for (int f = 0; f < T; ++f) {
    e.ape_root += (g.at(f, 0) - r.at(f, 0)).norm();
    e.ape_traj += (flat(g.at(f, 0)) - flat(r.at(f, 0))).norm();
    for (int j = 0; j < J; ++j) ape_global += (g.at(f, j) - r.at(f, j)).norm();
    for (int j = 1; j < J; ++j) ape_local += (local(g, lg, f, j) - local(r, lr, f, j)).norm();
  }
  e.ape_root /= T;
  e.ape_traj /= T;
  e.ape_global = ape_global / (static_cast<double>(T) * J);
  e.ape_local = ape_local / (static_cast<double>(T) * (J - 1));

  e.ave_root = (variance(T, [&](int f) { return g.at(f, 0); }) - variance(T, [&](int f) { return r.at(f, 0); })).norm();
  e.ave_traj = (variance(T, [&](int f) { return flat(g.at(f, 0)); }) -
                variance(T, [&](int f) { return flat(r.at(f, 0)); })).norm();
  for (int j = 0; j < J; ++j)
    e.ave_global += (variance(T, [&](int f) { return g.at(f, j); }) - variance(T, [&](int f) { return r.at(f, j); })).norm();
  for (int j = 1; j < J; ++j)
    e.ave_local += (variance(T, [&](int f) { return local(g, lg, f, j); }) -
                    variance(T, [&](int f) { return local(r, lr, f, j); })).norm();
  e.ave_global /= J;
  e.ave_local /= (J - 1);

  if (!part_joints.empty()) {
    for (int j : part_joints) {
      check(j >= 1 && j < J, "positional_errors: part joint " + std::to_string(j) + " is not a body joint 1..21");
      for (int f = 0; f < T; ++f) e.ape_part += (local(g, lg, f, j) - local(r, lr, f, j)).norm();
      e.ave_part += (variance(T, [&](int f) { return local(g, lg, f, j); }) -
                     variance(T, [&](int f) { return local(r, lr, f, j); })).norm();
    }
    const double n = static_cast<double>(part_joints.size());
    e.ape_part /= T * n;
    e.ave_part /= n;
    e.part_frames = T;
    e.part_sequences = 1;
  }
  return e;
}

PositionalErrors positional_errors_mean(const std::vector<PositionalErrors>& v) {
  PositionalErrors m;
  double frames = 0, seqs = 0, part_frames = 0, part_seqs = 0;
  for (const auto& e : v) {
    m.ape_part += e.part_frames * e.ape_part;
    m.ave_part += e.part_sequences * e.ave_part;
    part_frames += e.part_frames;
    part_seqs += e.part_sequences;
    const double w = e.frames;
    m.ape_root += w * e.ape_root;
    m.ape_traj += w * e.ape_traj;
    m.ape_local += w * e.ape_local;
    m.ape_global += w * e.ape_global;
    const double s = e.sequences;  // a set mean fed back in keeps its weight
    m.ave_root += s * e.ave_root;
    m.ave_traj += s * e.ave_traj;
    m.ave_local += s * e.ave_local;
    m.ave_global += s * e.ave_global;
    frames += w;
    seqs += s;
  }
  if (frames > 0) {
    m.ape_root /= frames; m.ape_traj /= frames; m.ape_local /= frames; m.ape_global /= frames;
  }
  if (seqs > 0) {
    m.ave_root /= seqs; m.ave_traj /= seqs; m.ave_local /= seqs; m.ave_global /= seqs;
  }
  if (part_frames > 0) m.ape_part /= part_frames;
  if (part_seqs > 0) m.ave_part /= part_seqs;
  m.frames = static_cast<int>(frames);
  m.sequences = static_cast<int>(seqs);
  m.part_frames = static_cast<int>(part_frames);
  m.part_sequences = static_cast<int>(part_seqs);
  return m;
}

AnimatorParams animator_params_default() { return AnimatorParams{}; }

AnimatorMetrics animator_metrics(const JointTrack& t, const AnimatorParams& p) {
  joint_track_validate(t, "animator_metrics");
  check(p.ankle_contact_height > 0 && p.foot_contact_height > 0 && p.contact_vertical_speed > 0 && p.skate_speed > 0,
        "animator_metrics: thresholds must be positive");
  AnimatorMetrics a;
  a.frames = t.frames;
  double skate_sum = 0, depth_sum = 0;
  long skating = 0, penetrating_frames = 0;
  for (int f = 0; f < t.frames; ++f) {
    bool below = false;
    for (int j : kFootJoints) {
      const double depth = std::max(0.0, -t.at(f, j).z());
      depth_sum += depth;
      a.penetration_max = std::max(a.penetration_max, depth);
      below = below || depth > 0;
      ++a.foot_samples;
      if (f + 1 >= t.frames) continue;
      const Vec3& p0 = t.at(f, j);
      const Vec3& p1 = t.at(f + 1, j);
      const double h = is_ankle(j) ? p.ankle_contact_height : p.foot_contact_height;
      const double vz = std::abs(p1.z() - p0.z()) * t.fps;
      ++a.foot_step_samples;
      if (std::max(p0.z(), p1.z()) < h && vz < p.contact_vertical_speed) {
        const double v = std::hypot(p1.x() - p0.x(), p1.y() - p0.y()) * t.fps;
        skate_sum += v;
        if (v > p.skate_speed) ++skating;
        ++a.contact_samples;
      }
    }
    if (below) ++penetrating_frames;
  }
  if (a.contact_samples > 0) {
    a.foot_skate_speed = skate_sum / a.contact_samples;
    a.foot_skate_ratio = static_cast<double>(skating) / a.contact_samples;
  }
  if (a.foot_step_samples > 0) a.foot_contact_ratio = static_cast<double>(a.contact_samples) / a.foot_step_samples;
  if (a.foot_samples > 0) a.penetration_mean = depth_sum / a.foot_samples;
  if (a.frames > 0) a.penetration_ratio = static_cast<double>(penetrating_frames) / a.frames;

  double jerk_sum = 0;
  const double fps3 = t.fps * t.fps * t.fps;
  for (int f = 0; f + 3 < t.frames; ++f)
    for (int j = 0; j < kNumBodyJoints; ++j) {
      const Vec3 d3 = t.at(f + 3, j) - 3.0 * t.at(f + 2, j) + 3.0 * t.at(f + 1, j) - t.at(f, j);
      jerk_sum += d3.norm() * fps3;
      ++a.jerk_samples;
    }
  if (a.jerk_samples > 0) a.jitter = jerk_sum / a.jerk_samples;
  return a;
}

AnimatorMetrics animator_metrics_mean(const std::vector<AnimatorMetrics>& v) {
  AnimatorMetrics m;
  double skate = 0, skating = 0, depth = 0, penetrating = 0, jerk = 0;
  for (const auto& a : v) {
    skate += a.foot_skate_speed * a.contact_samples;
    skating += a.foot_skate_ratio * a.contact_samples;
    depth += a.penetration_mean * a.foot_samples;
    penetrating += a.penetration_ratio * a.frames;
    jerk += a.jitter * a.jerk_samples;
    m.penetration_max = std::max(m.penetration_max, a.penetration_max);
    m.contact_samples += a.contact_samples;
    m.foot_step_samples += a.foot_step_samples;
    m.foot_samples += a.foot_samples;
    m.frames += a.frames;
    m.jerk_samples += a.jerk_samples;
  }
  if (m.contact_samples > 0) {
    m.foot_skate_speed = skate / m.contact_samples;
    m.foot_skate_ratio = skating / m.contact_samples;
  }
  if (m.foot_step_samples > 0) m.foot_contact_ratio = static_cast<double>(m.contact_samples) / m.foot_step_samples;
  if (m.foot_samples > 0) m.penetration_mean = depth / m.foot_samples;
  if (m.frames > 0) m.penetration_ratio = penetrating / m.frames;
  if (m.jerk_samples > 0) m.jitter = jerk / m.jerk_samples;
  return m;
}

double cosine_similarity(const float* a, const float* b, int n) {
  check(n > 0, "cosine_similarity: empty vectors");
  double ab = 0, aa = 0, bb = 0;
  for (int i = 0; i < n; ++i) {
    ab += static_cast<double>(a[i]) * b[i];
    aa += static_cast<double>(a[i]) * a[i];
    bb += static_cast<double>(b[i]) * b[i];
  }
  if (aa == 0 || bb == 0) return 0.0;
  return ab / std::sqrt(aa * bb);
}

double temos_score(const float* generated_mu, const float* reference_mu, int n) {
  return (1.0 + cosine_similarity(generated_mu, reference_mu, n)) / 2.0;
}

RetrievalScores retrieval_scores(const std::vector<std::vector<double>>& similarity) {
  RetrievalScores r;
  if (similarity.empty()) return r;
  r.candidates = static_cast<int>(similarity[0].size());
  std::vector<int> ranks;
  for (size_t i = 0; i < similarity.size(); ++i) {
    const auto& row = similarity[i];
    check(static_cast<int>(row.size()) == r.candidates && r.candidates >= 1,
          "retrieval_scores: query " + std::to_string(i) + " has " + std::to_string(row.size()) +
              " candidates, expected " + std::to_string(r.candidates));
    for (double s : row) check(std::isfinite(s), "retrieval_scores: non-finite similarity in query " + std::to_string(i));
    int rank = 1;
    for (size_t k = 1; k < row.size(); ++k)
      if (row[k] >= row[0]) ++rank;
    ranks.push_back(rank);
  }
  const double n = static_cast<double>(ranks.size());
  for (int k : ranks) {
    r.r1 += k <= 1;
    r.r2 += k <= 2;
    r.r3 += k <= 3;
    r.r5 += k <= 5;
    r.r10 += k <= 10;
  }
  r.r1 /= n; r.r2 /= n; r.r3 /= n; r.r5 /= n; r.r10 /= n;
  std::sort(ranks.begin(), ranks.end());
  const size_t m = ranks.size();
  r.median_rank = m % 2 ? ranks[m / 2] : 0.5 * (ranks[m / 2 - 1] + ranks[m / 2]);
  r.queries = static_cast<int>(m);
  return r;
}

}  // namespace sinc
