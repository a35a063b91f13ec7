#include <gtest/gtest.h>

#include <random>

#include "sinc/features.h"
#include "sinc/kinematics.h"
#include "sinc/resample.h"
#include "sinc/skeleton.h"

using namespace sinc;

namespace {
// A plausible random motion: smooth random joint rotations, a walking-like trajectory.
Motion random_motion(int T, unsigned seed, double heading) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  Motion m(T, 20.0);
  std::vector<Vec3> a(22), b(22);
  for (int j = 0; j < 22; ++j) a[j] = Vec3(u(rng), u(rng), u(rng)), b[j] = Vec3(u(rng), u(rng), u(rng));
  for (int t = 0; t < T; ++t) {
    const double s = t / 10.0;
    for (int j = 1; j < 22; ++j) m.set_axis_angle(t, j, a[j] * std::sin(s) + b[j] * 0.3);
    m.set_rotation(t, 0, axis_rotation('Z', heading + 0.1 * std::sin(s)) * y_up_to_z_up() *
                             axis_angle_to_matrix(a[0] * 0.2 * std::sin(s)));
    m.set_translation(t, Vec3(0.05 * t * std::cos(heading) + 3.0, 0.05 * t * std::sin(heading) - 1.0,
                              0.9 + 0.02 * std::sin(s)));
  }
  return m;
}
}  // namespace

TEST(Features, LayoutAndDimensions) {
  const Motion m = random_motion(30, 1, 0.4);
  const auto f = motion_to_features(m);
  ASSERT_EQ(f.size(), 30u * kFeatureDim);
  EXPECT_FLOAT_EQ(f[0], static_cast<float>(m.translation(0).z()));
  EXPECT_EQ(f[1], 0.f);
  EXPECT_EQ(f[2], 0.f);
  // Ground speed is invariant under canonicalisation.
  const Vec3 d = m.translation(5) - m.translation(4);
  const double v = std::hypot(f[5 * kFeatureDim + 1], f[5 * kFeatureDim + 2]);
  EXPECT_NEAR(v, std::hypot(d.x(), d.y()), 1e-6);
}

TEST(Features, FeaturesToRotationsToFeaturesRoundTrip) {
  for (unsigned seed = 0; seed < 5; ++seed) {
    const Motion m = random_motion(40, seed, 0.7 * seed);
    const auto f = motion_to_features(m);
    const Motion back = features_to_motion(f.data(), 40, 20.0);
    const auto f2 = motion_to_features(back);
    ASSERT_EQ(f.size(), f2.size());
    double err = 0;
    for (size_t i = 0; i < f.size(); ++i) err = std::max(err, static_cast<double>(std::abs(f[i] - f2[i])));
    EXPECT_LT(err, 1e-5) << seed;
  }
}

TEST(Features, InverseGivesCanonicalMotion) {
  const Motion m = random_motion(25, 7, 1.9);
  const Motion canon = canonicalize(m);
  const auto f = motion_to_features(m);
  const Motion back = features_to_motion(f.data(), 25, 20.0);
  // Same joint positions as the canonicalised motion, trajectory starting at the xy origin.
  const auto P = forward_kinematics(canon), Q = forward_kinematics(back);
  for (size_t i = 0; i < P.size(); ++i) EXPECT_NEAR((P[i] - Q[i]).norm(), 0.0, 1e-5);
  EXPECT_NEAR(back.translation(0).x(), 0.0, 1e-12);
  EXPECT_NEAR(back.translation(0).y(), 0.0, 1e-12);
  // Canonicalising twice changes nothing beyond the first time's heading removal.
  const Motion twice = canonicalize(canon);
  const auto f1 = motion_to_features(canon), f2 = motion_to_features(twice);
  for (size_t i = 0; i < f1.size(); ++i) EXPECT_NEAR(f1[i], f2[i], 1e-5);
}

// Root velocity in each frame's heading frame: the inverse recovers the same motion, the speed
// is the same, and a walk bent onto a circle (the heading turning at a constant rate) keeps a
// near-constant velocity where the world-frame one turns through every direction.
TEST(Features, HeadingFrameRootVelocityRoundTripsAndStaysConstantOnACircle) {
  for (unsigned seed = 0; seed < 3; ++seed) {
    const Motion m = random_motion(40, seed, 0.9 * seed);
    const auto f = motion_to_features(m, RootVelocityFrame::Heading);
    const auto fw = motion_to_features(m);
    const Motion back = features_to_motion(f.data(), 40, 20.0, RootVelocityFrame::Heading);
    const auto P = forward_kinematics(canonicalize(m)), Q = forward_kinematics(back);
    for (size_t i = 0; i < P.size(); ++i) ASSERT_NEAR((P[i] - Q[i]).norm(), 0.0, 1e-5) << seed;
    for (int t = 1; t < 40; ++t) {
      const float* a = &f[t * kFeatureDim];
      const float* b = &fw[t * kFeatureDim];
      EXPECT_NEAR(std::hypot(a[1], a[2]), std::hypot(b[1], b[2]), 1e-6);
      for (int k = 3; k < kFeatureDim; ++k) ASSERT_EQ(a[k], b[k]);  // only the velocity differs
      EXPECT_EQ(a[0], b[0]);
    }
  }
  // A body walking a circle of radius 2 m, facing along its path, turning 90 degrees per second.
  const int T = 80;
  Motion circle(T, 20.0);
  const double rest_heading = root_heading(y_up_to_z_up());
  for (int t = 0; t < T; ++t) {
    const double a = 0.5 * M_PI * t / 20.0;
    circle.set_translation(t, Vec3(2 * std::cos(a), 2 * std::sin(a), 0.9));
    // Facing along the path's tangent (-sin a, cos a): heading a + pi/2.
    circle.set_rotation(t, 0, axis_rotation('Z', a + M_PI / 2 - rest_heading) * y_up_to_z_up());
  }
  const auto h = motion_to_features(circle, RootVelocityFrame::Heading);
  const auto w = motion_to_features(circle);
  double h_spread = 0, w_spread = 0;
  for (int t = 2; t < T; ++t)
    for (int k : {1, 2}) {
      h_spread = std::max(h_spread, static_cast<double>(std::abs(h[t * kFeatureDim + k] - h[1 * kFeatureDim + k])));
      w_spread = std::max(w_spread, static_cast<double>(std::abs(w[t * kFeatureDim + k] - w[1 * kFeatureDim + k])));
    }
  const double step = 2 * 0.5 * M_PI / 20.0;  // 0.157 m per frame
  EXPECT_LT(h_spread, 1e-3 * step);
  EXPECT_GT(w_spread, step);
  // Its length is the chord of one frame's arc.
  EXPECT_NEAR(std::hypot(h[5 * kFeatureDim + 1], h[5 * kFeatureDim + 2]), 2 * 2 * std::sin(0.5 * M_PI / 40.0), 1e-5);
}

TEST(Features, NormalizerRoundTrip) {
  std::vector<std::vector<float>> sets = {motion_to_features(random_motion(30, 1, 0.1)),
                                          motion_to_features(random_motion(20, 2, 2.0))};
  const Normalizer z = Normalizer::fit(sets);
  ASSERT_TRUE(z.valid());
  auto x = sets[0];
  z.apply(x.data(), 30);
  z.inverse(x.data(), 30);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], sets[0][i], 1e-5);
}

TEST(Features, BadInputGivesErrors) {
  EXPECT_THROW(features_to_motion(nullptr, 3, 20.0), std::runtime_error);
  Motion empty(0, 20.0);
  EXPECT_THROW(motion_to_features(empty), std::runtime_error);
  std::vector<float> f(kFeatureDim * 2, 0.f);
  f[7] = std::nanf("");
  EXPECT_THROW(features_to_motion(f.data(), 2, 20.0), std::runtime_error);
}

TEST(Resample, HalvesFrameRateAndKeepsEndpoints) {
  const Motion m = random_motion(41, 3, 0.0);
  const Motion r = resample(m, 10.0);
  EXPECT_EQ(r.frames(), 21);
  EXPECT_DOUBLE_EQ(r.fps, 10.0);
  for (int t = 0; t < r.frames(); ++t) {
    EXPECT_NEAR((r.translation(t) - m.translation(2 * t)).norm(), 0.0, 1e-12);
    for (int j = 0; j < 22; ++j)
      EXPECT_NEAR(rotation_angle_between(r.rotation(t, j), m.rotation(2 * t, j)), 0.0, 1e-9);
  }
  const Motion up = resample(m, 40.0);
  EXPECT_EQ(up.frames(), 81);
  EXPECT_THROW(resample(m, 0.0), std::runtime_error);
}
