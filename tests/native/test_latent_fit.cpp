// Tests of fit_latent (sinc/latent_fit.h): its forward kinematics agree with the decoded
// motion's, the optimisation moves the decoded motion onto its constraints, it is
// deterministic, and bad constraints are errors naming them.
#include <gtest/gtest.h>

#include <ATen/Parallel.h>

#include <cmath>
#include <string>
#include <vector>

#include "model/model_impl.h"
#include "sinc/error.h"
#include "sinc/features.h"
#include "sinc/kinematics.h"
#include "sinc/latent_fit.h"
#include "sinc/model.h"
#include "sinc/skeleton.h"
#include "tiny_model.h"

namespace {
using namespace sinc_test_tiny;

sinc::Model tiny_model() {
  sinc::Model m(tiny_config(), tiny_vectors(), 3);
  sinc::Dataset d = tiny_dataset();
  std::vector<std::vector<float>> f;
  for (auto& c : d.clips) f.push_back(sinc::motion_to_features(c.motion));
  m.set_normalizer(sinc::Normalizer::fit(f));
  return m;
}

constexpr int kFrames = 30;

class LatentFitTest : public ::testing::Test {
 protected:
  void SetUp() override { at::set_num_threads(1); }
  sinc::Model model = tiny_model();
  std::vector<float> z0 = model.sample_latents("walk forward", kFrames, 1, 5, false);
};

TEST_F(LatentFitTest, ItsKinematicsAreTheDecodedMotions) {
  // Constraints taken from the decoded motion itself cost nothing before the first step.
  const sinc::Motion decoded = model.decode(z0, kFrames)[0];
  const auto joints = sinc::forward_kinematics(decoded, 22);
  sinc::LatentFitConstraints c;
  for (int t = 0; t < kFrames; ++t) {
    c.pelvis_xy.push_back(joints[static_cast<size_t>(t) * 22].x());
    c.pelvis_xy.push_back(joints[static_cast<size_t>(t) * 22].y());
    c.pelvis_weight.push_back(1.0);
    c.heading.push_back(sinc::root_heading(decoded.rotation(t, 0)));
    c.heading_weight.push_back(1.0);
  }
  for (int t : {0, 17, kFrames - 1})
    for (int j : {0, 10, 20}) {
      c.joints.push_back({t, j, joints[static_cast<size_t>(t) * 22 + j], false, 1.0});
      c.joints.push_back({t, j, joints[static_cast<size_t>(t) * 22 + j] - joints[static_cast<size_t>(t) * 22], true, 1.0});
    }
  sinc::LatentFitParams p;
  p.iterations = 0;
  const sinc::LatentFit fit = sinc::fit_latent(model, z0, kFrames, c, p);
  ASSERT_EQ(fit.losses.size(), 1u);
  EXPECT_LT(fit.losses[0], 1e-10);
  EXPECT_EQ(fit.z, z0);
  const auto again = sinc::forward_kinematics(fit.motion, 22);
  for (size_t i = 0; i < joints.size(); ++i) EXPECT_LT((again[i] - joints[i]).norm(), 1e-5);
}

TEST_F(LatentFitTest, StepsMoveTheMotionOntoItsConstraintsAndRepeat) {
  const sinc::Motion decoded = model.decode(z0, kFrames)[0];
  const auto joints = sinc::forward_kinematics(decoded, 22);
  // The right wrist 20 cm higher at the last frame, relative to the pelvis.
  sinc::LatentFitConstraints c;
  const size_t last = static_cast<size_t>(kFrames - 1) * 22;
  c.joints.push_back({kFrames - 1, sinc::SMPL_RIGHT_WRIST,
                      joints[last + sinc::SMPL_RIGHT_WRIST] - joints[last] + sinc::Vec3(0, 0, 0.2), true, 1.0});
  sinc::LatentFitParams p;
  p.iterations = 60;
  p.learning_rate = 0.1;
  p.prior_weight = 0;  // the untrained tiny decoder moves the wrist little per unit of z
  const sinc::LatentFit fit = sinc::fit_latent(model, z0, kFrames, c, p);
  ASSERT_EQ(fit.losses.size(), 61u);
  EXPECT_NEAR(fit.losses.front(), 0.04, 1e-4);  // (0.2 m)^2
  EXPECT_LT(fit.losses.back(), 0.25 * fit.losses.front());
  const auto got = sinc::forward_kinematics(fit.motion, 22);
  const double rise = (got[last + sinc::SMPL_RIGHT_WRIST] - got[last]).z() -
                      (joints[last + sinc::SMPL_RIGHT_WRIST] - joints[last]).z();
  EXPECT_GT(rise, 0.1);
  EXPECT_EQ(fit.contacts.size(), static_cast<size_t>(kFrames) * 4);
  // The same inputs give the same latent, bit for bit.
  EXPECT_EQ(sinc::fit_latent(model, z0, kFrames, c, p).z, fit.z);
}

// A whole target clip is scored as training scores a reconstruction (smooth-L1 of the
// decoder's normalised output against the clip's normalised features), and the steps lower it.
TEST_F(LatentFitTest, AWholeClipTargetIsTheTrainingsReconstructionLoss) {
  sinc::Dataset data = tiny_dataset();
  sinc::Motion clip = data.clips[0].motion;
  ASSERT_GE(clip.frames(), kFrames);
  clip = clip.slice(0, kFrames);
  sinc::LatentFitParams p;
  p.iterations = 0;
  sinc::LatentFitConstraints real;
  real.motion = clip;
  const double start = sinc::fit_latent(model, z0, kFrames, real, p).losses[0];
  {  // the same term by hand
    torch::NoGradGuard no_grad;
    auto& vae = *model.impl().vae;
    vae.eval();
    auto z = torch::from_blob(z0.data(), {1, static_cast<int64_t>(z0.size())}, torch::kFloat32).clone();
    auto out = vae.decoder->forward(z, torch::ones({1, kFrames}, torch::kBool), true).narrow(-1, 0, sinc::kFeatureDim);
    auto f = sinc::motion_to_features(clip, model.config().root_velocity);
    model.normalizer().apply(f.data(), kFrames);
    auto target = torch::from_blob(f.data(), {1, kFrames, sinc::kFeatureDim}, torch::kFloat32);
    EXPECT_NEAR(start, torch::smooth_l1_loss(out, target, at::Reduction::Mean, 1.0).item<double>(), 1e-6);
  }
  real.motion_weight = 2.0;
  EXPECT_NEAR(sinc::fit_latent(model, z0, kFrames, real, p).losses[0], 2.0 * start, 1e-5 * start);
  real.motion_weight = 1.0;
  p.iterations = 40;
  p.learning_rate = 0.1;
  p.prior_weight = 0;
  const sinc::LatentFit fit = sinc::fit_latent(model, z0, kFrames, real, p);
  EXPECT_NEAR(fit.losses.front(), start, 1e-6 * start);
  EXPECT_LT(fit.losses.back(), 0.9 * start);
  EXPECT_EQ(sinc::fit_latent(model, z0, kFrames, real, p).z, fit.z);
}

TEST_F(LatentFitTest, BadInputIsAnErrorNamingIt) {
  auto expect_error = [&](const std::vector<float>& z, int frames, const sinc::LatentFitConstraints& c,
                          const std::string& needle) {
    try {
      sinc::fit_latent(model, z, frames, c);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const sinc::Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  sinc::LatentFitConstraints none;
  expect_error(std::vector<float>(3, 0.f), kFrames, none, "z0 needs latent_dim");
  expect_error(z0, 1, none, "frames must be in");
  expect_error(z0, 10000, none, "frames must be in");
  std::vector<float> nan_z = z0;
  nan_z[2] = NAN;
  expect_error(nan_z, kFrames, none, "non-finite z0");
  sinc::LatentFitConstraints short_track;
  short_track.pelvis_xy = {0, 0};
  short_track.pelvis_weight = {1};
  expect_error(z0, kFrames, short_track, "pelvis_xy needs frames * 2");
  sinc::LatentFitConstraints bad_joint;
  bad_joint.joints.push_back({0, 22, sinc::Vec3::Zero(), true, 1.0});
  expect_error(z0, kFrames, bad_joint, "outside SMPL's 22 joints");
  sinc::LatentFitConstraints bad_frame;
  bad_frame.joints.push_back({kFrames, 0, sinc::Vec3::Zero(), true, 1.0});
  expect_error(z0, kFrames, bad_frame, "outside the clip");
  sinc::LatentFitConstraints nan_joint;
  nan_joint.joints.push_back({0, 0, sinc::Vec3(NAN, 0, 0), true, 1.0});
  expect_error(z0, kFrames, nan_joint, "non-finite joint constraint");
  sinc::LatentFitConstraints bad_heading;
  bad_heading.heading = {0.0};
  bad_heading.heading_weight = {1.0};
  expect_error(z0, kFrames, bad_heading, "heading and heading_weight need one value per frame");
  sinc::LatentFitConstraints short_motion;
  short_motion.motion = sinc::Motion(kFrames - 1, 20.0);
  expect_error(z0, kFrames, short_motion, "the target motion has 29 frames");
  sinc::LatentFitConstraints other_fps;
  other_fps.motion = sinc::Motion(kFrames, 30.0);
  expect_error(z0, kFrames, other_fps, "must be at the model's");
  sinc::LatentFitConstraints negative;
  negative.motion = sinc::Motion(kFrames, 20.0);
  negative.motion_weight = -1;
  expect_error(z0, kFrames, negative, "motion_weight must be finite");
}

}  // namespace
