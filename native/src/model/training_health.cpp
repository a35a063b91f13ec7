// Training health: figures that show at once whether the model is
// learning gait, logged every N steps as one JSON line.
#include "training_health.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

#include "sinc/gait.h"
#include "sinc/locomotion_augment.h"

namespace sinc {
namespace detail {

namespace {
constexpr double kProbeCropSeconds = 3.0;
constexpr int kProbeOffsets = 6;
constexpr double kTextSeconds = 5.0;
// The circles training bends from walks (--augment-locomotion): their reconstructed turn drifted
// between checkpoints (docs/COVERAGE.md: 253-281° at one, -64 to 316° 45 minutes later).
constexpr double kCircleDegreesPerSecond = 75.0;

nlohmann::ordered_json gait_json(const GaitFigures& g) {
  return {{"thigh_swing_deg", g.thigh_swing_deg}, {"cadence", g.cadence},
          {"stance_slip", std::isfinite(g.stance_slip) ? g.stance_slip : -1.0},
          {"travel_along_facing_m", g.travel_along_facing_m}, {"turn_deg", g.turn_deg}};
}

GaitFigures mean_figures(const std::vector<GaitFigures>& v) {
  GaitFigures m;
  int slip_n = 0;
  for (const auto& g : v) {
    m.thigh_swing_deg += g.thigh_swing_deg / v.size();
    m.cadence += g.cadence / v.size();
    m.travel_along_facing_m += g.travel_along_facing_m / v.size();
    m.turn_deg += g.turn_deg / v.size();
    if (std::isfinite(g.stance_slip)) { m.stance_slip += g.stance_slip; ++slip_n; }
  }
  m.stance_slip = slip_n ? m.stance_slip / slip_n : NAN;
  return m;
}
}  // namespace

HealthProbe health_probe_make(const std::vector<const Clip*>& clips, double fps) {
  HealthProbe probe;
  const int crop = static_cast<int>(std::lround(kProbeCropSeconds * fps));
  for (const char* content : {"walk", "run"}) {
    int taken = 0;
    for (const Clip* c : clips) {
      if (c->content != content || taken == 2) continue;
      Motion m = at_fps(c->motion, fps);
      if (m.frames() < crop + kProbeOffsets * 2) continue;
      probe.clips.push_back(std::move(m));
      ++taken;
    }
  }
  probe.crop_frames = crop;
  probe.prompts = {"walk forward", "run forward", "walk backwards", "walk in a circle"};
  return probe;
}

std::string health_json(Model& model, const HealthProbe& probe, int64_t step) {
  auto& impl = model.impl();
  const double fps = model.config().fps;
  nlohmann::ordered_json line = {{"type", "health"}, {"step", step}};
  if (!probe.clips.empty()) {
    // Crops of each probe clip at several offsets: does mu follow the gait's phase (spread)
    // or drown in the posterior noise (sigma)? And does the decoder step from mu?
    double spread = 0, sigma = 0;
    std::vector<GaitFigures> recon, real;
    for (const Motion& clip : probe.clips) {
      const int room = clip.frames() - probe.crop_frames;
      std::vector<Sample> samples;
      std::vector<Motion> crops;
      for (int k = 0; k < kProbeOffsets; ++k) {
        const int start = room * k / (kProbeOffsets - 1);
        crops.push_back(clip.slice(start, start + probe.crop_frames));
        Sample smp;
        smp.features = motion_to_features(crops.back(), impl.config.root_velocity);
        smp.frames = probe.crop_frames;
        impl.normalizer.apply(smp.features.data(), smp.frames);
        samples.push_back(std::move(smp));
      }
      torch::Tensor mu;
      {
        torch::NoGradGuard no_grad;
        impl.vae->eval();
        auto batch = collate(samples, *impl.vectors, impl.device);
        auto d = impl.vae->motion_encoder->forward(batch.features, batch.valid);
        mu = d.mu.to(torch::kCPU).contiguous();
        spread += mu.std(0, /*unbiased=*/false).mean().item<double>() / probe.clips.size();
        sigma += torch::exp(d.logvar * 0.5).mean().item<double>() / probe.clips.size();
      }
      std::vector<float> z(mu.data_ptr<float>(), mu.data_ptr<float>() + mu.numel());
      for (const Motion& m : model.decode(z, probe.crop_frames, false))
        recon.push_back(gait_figures(joint_track_from_motion(m)));
      for (const Motion& m : crops) real.push_back(gait_figures(joint_track_from_motion(m)));
    }
    // The walk probes bent onto a circle: does the decoder keep the turn?
    std::vector<Sample> bent;
    std::vector<double> real_turn;
    for (const Motion& clip : probe.clips) {
      if (clip.frames() < probe.crop_frames || bent.size() == 2) break;  // the walks come first
      const Motion circle = bent_onto_circle(clip.slice(0, probe.crop_frames), kCircleDegreesPerSecond);
      real_turn.push_back(gait_figures(joint_track_from_motion(circle)).turn_deg);
      Sample smp;
      smp.features = motion_to_features(circle, impl.config.root_velocity);
      smp.frames = probe.crop_frames;
      impl.normalizer.apply(smp.features.data(), smp.frames);
      bent.push_back(std::move(smp));
    }
    if (!bent.empty()) {
      torch::Tensor mu;
      {
        torch::NoGradGuard no_grad;
        impl.vae->eval();
        auto batch = collate(bent, *impl.vectors, impl.device);
        mu = impl.vae->motion_encoder->forward(batch.features, batch.valid).mu.to(torch::kCPU).contiguous();
      }
      std::vector<float> z(mu.data_ptr<float>(), mu.data_ptr<float>() + mu.numel());
      double got = 0, want = 0;
      const auto decoded = model.decode(z, probe.crop_frames, false);
      for (size_t i = 0; i < decoded.size(); ++i) {
        got += gait_figures(joint_track_from_motion(decoded[i])).turn_deg / decoded.size();
        want += real_turn[i] / decoded.size();
      }
      line["circle"] = {{"real_turn_deg", want}, {"reconstructed_turn_deg", got}};
    }
    line["mu_spread"] = spread;
    line["sigma"] = sigma;
    line["real"] = gait_json(mean_figures(real));
    line["reconstructed"] = gait_json(mean_figures(recon));
  }
  // Prompts as users get them (a seeded sample of the text's latent), and from the latent mean.
  const int frames = std::min(model.config().max_frames, static_cast<int>(std::lround(kTextSeconds * fps)));
  for (bool mean : {false, true}) {
    nlohmann::ordered_json& prompts = line[mean ? "text_mean" : "text"];
    prompts = nlohmann::ordered_json::object();
    for (const std::string& prompt : probe.prompts) {
      const Motion m = model.generate_frames(prompt, frames, 1, 0, mean, false)[0];
      prompts[prompt] = gait_json(gait_figures(joint_track_from_motion(m)));
    }
  }
  impl.vae->train();
  return line.dump();
}

}  // namespace detail
}  // namespace sinc
