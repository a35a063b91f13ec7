#include "sinc/features.h"

#include <cmath>

#include "sinc/error.h"

namespace sinc {

double root_heading(const Mat3& global_orientation) {
  Vec3 f = global_orientation * Vec3::UnitZ();
  if (std::hypot(f.x(), f.y()) < 1e-3) f = global_orientation * Vec3::UnitY();  // lying flat: the body's up axis
  return std::atan2(f.y(), f.x());
}

namespace {
// Heading rotation R (about world Z) removed from every frame. The reference (TEMOS smplvelp)
// zeroes the x, y components of the frame-0 axis-angle and adds pi/2 to z; that is not
// idempotent (a canonical motion canonicalises to a different one: measured 0.36-0.87 feature
// error on a round trip), so we take the exact heading of the body's forward direction
// (rest +Z) instead, with the reference's canonical facing at heading 0: R = Rz(phi + pi),
// phi the forward direction's angle. The canonical body faces world -X at frame 0.
Mat3 canonical_rotation(const Motion& m) { return axis_rotation('Z', root_heading(m.rotation(0, 0)) + M_PI); }

// The ground-plane vector (x, y) turned by `angle` about Z.
void rotate_ground(double angle, double& x, double& y) {
  const double c = std::cos(angle), s = std::sin(angle), rx = c * x - s * y;
  y = s * x + c * y;
  x = rx;
}
}  // namespace

Motion canonicalize(const Motion& m) {
  m.validate("canonicalize");
  check(m.frames() > 0, "canonicalize: motion has no frames");
  const Mat3 Rt = canonical_rotation(m).transpose();
  Motion out = m;
  const Vec3 origin = m.translation(0);
  for (int t = 0; t < m.frames(); ++t) {
    out.set_rotation(t, 0, Rt * m.rotation(t, 0));
    Vec3 d = m.translation(t) - origin;
    d.z() = 0.0;
    Vec3 p = Rt * d;  // Rt rotates about Z only, so z stays 0
    p.z() = m.translation(t).z();
    out.set_translation(t, p);
  }
  return out;
}

std::vector<float> motion_to_features(const Motion& m_in, RootVelocityFrame frame) {
  check(m_in.num_joints >= 22, "motion_to_features: motion needs 22 joints");
  const Motion m = canonicalize(m_in);
  const int T = m.frames();
  std::vector<float> f(static_cast<size_t>(T) * kFeatureDim);
  for (int t = 0; t < T; ++t) {
    float* row = &f[static_cast<size_t>(t) * kFeatureDim];
    const Vec3 p = m.translation(t);
    row[0] = static_cast<float>(p.z());
    if (t == 0) {
      row[1] = row[2] = 0.f;
    } else {
      const Vec3 q = m.translation(t - 1);
      double dx = p.x() - q.x(), dy = p.y() - q.y();
      if (frame == RootVelocityFrame::Heading) rotate_ground(-root_heading(m.rotation(t, 0)), dx, dy);
      row[1] = static_cast<float>(dx);
      row[2] = static_cast<float>(dy);
    }
    for (int j = 0; j < 22; ++j) {
      const Vec6 d = matrix_to_6d(m.rotation(t, j));
      for (int k = 0; k < 6; ++k) row[3 + j * 6 + k] = static_cast<float>(d[k]);
    }
  }
  return f;
}

Motion features_to_motion(const float* features, int frames, double fps, RootVelocityFrame frame) {
  check(frames > 0, "features_to_motion: no frames");
  check(features != nullptr, "features_to_motion: null feature pointer");
  Motion m(frames, fps, 22);
  double x = 0.0, y = 0.0;
  for (int t = 0; t < frames; ++t) {
    const float* row = &features[static_cast<size_t>(t) * kFeatureDim];
    for (int k = 0; k < kFeatureDim; ++k)
      if (!std::isfinite(row[k])) throw Error("features_to_motion: non-finite feature at frame " + std::to_string(t));
    for (int j = 0; j < 22; ++j) {
      Vec6 d;
      for (int k = 0; k < 6; ++k) d[k] = row[3 + j * 6 + k];
      m.set_rotation(t, j, rotation_6d_to_matrix(d));
    }
    if (t > 0) {
      double dx = row[1], dy = row[2];
      if (frame == RootVelocityFrame::Heading) rotate_ground(root_heading(m.rotation(t, 0)), dx, dy);
      x += dx;
      y += dy;
    }
    m.set_translation(t, Vec3(x, y, row[0]));
  }
  return m;
}

Normalizer Normalizer::fit(const std::vector<std::vector<float>>& sets) {
  std::vector<double> sum(kFeatureDim, 0.0), sq(kFeatureDim, 0.0);
  size_t n = 0;
  for (const auto& s : sets) {
    check(s.size() % kFeatureDim == 0, "Normalizer::fit: feature array size is not a multiple of 135");
    for (size_t i = 0; i < s.size(); i += kFeatureDim) {
      for (int k = 0; k < kFeatureDim; ++k) {
        sum[k] += s[i + k];
        sq[k] += static_cast<double>(s[i + k]) * s[i + k];
      }
      ++n;
    }
  }
  check(n > 1, "Normalizer::fit: need at least two frames");
  Normalizer z;
  z.mean.resize(kFeatureDim);
  z.std.resize(kFeatureDim);
  for (int k = 0; k < kFeatureDim; ++k) {
    const double mu = sum[k] / n;
    const double var = std::max(0.0, (sq[k] - n * mu * mu) / (n - 1));  // unbiased, as torch.std
    z.mean[k] = static_cast<float>(mu);
    z.std[k] = static_cast<float>(std::sqrt(var));
  }
  return z;
}

void Normalizer::apply(float* x, int frames) const {
  check(valid(), "Normalizer: statistics missing");
  for (int t = 0; t < frames; ++t)
    for (int k = 0; k < kFeatureDim; ++k) {
      float& v = x[static_cast<size_t>(t) * kFeatureDim + k];
      v = (v - mean[k]) / (std[k] + kEps);
    }
}

void Normalizer::inverse(float* x, int frames) const {
  check(valid(), "Normalizer: statistics missing");
  for (int t = 0; t < frames; ++t)
    for (int k = 0; k < kFeatureDim; ++k) {
      float& v = x[static_cast<size_t>(t) * kFeatureDim + k];
      v = v * (std[k] + kEps) + mean[k];
    }
}

}  // namespace sinc
